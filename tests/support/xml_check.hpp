#pragma once
// A tiny XML parser for checking the SVG the report writes: elements,
// attributes (quoted), text, comments, <?xml?> and <!DOCTYPE> skipped. It
// throws std::runtime_error (with the byte offset) on anything that is not
// well-formed: unbalanced or crossed tags, unquoted or duplicate attributes,
// a stray '<' or '&' in text, an unknown entity.
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace kt::test {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::string text;  ///< concatenated character data directly inside, entities decoded
  std::vector<std::unique_ptr<XmlElement>> children;

  std::string attr(const std::string& key) const {
    auto it = attrs.find(key);
    return it == attrs.end() ? std::string() : it->second;
  }
  bool has_class(const std::string& cls) const;
  /// All descendants (and this) with the element name; "*" for any.
  std::vector<const XmlElement*> find_all(const std::string& name) const;
  /// Descendants whose class attribute holds `cls`.
  std::vector<const XmlElement*> with_class(const std::string& cls) const;
  /// All text below this element.
  std::string all_text() const;
};

/// Parses one document with a single root element.
std::unique_ptr<XmlElement> parse_xml(const std::string& text);

}  // namespace kt::test

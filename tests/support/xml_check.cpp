#include "support/xml_check.hpp"

#include <cctype>
#include <sstream>
#include <stdexcept>

namespace kt::test {
namespace {

struct Parser {
  const std::string& s;
  std::size_t i = 0;

  [[noreturn]] void fail(const std::string& what) const {
    std::ostringstream m;
    m << "XML error at byte " << i << ": " << what << " near '" << s.substr(i, 40) << "'";
    throw std::runtime_error(m.str());
  }
  bool starts(const char* p) const { return s.compare(i, std::char_traits<char>::length(p), p) == 0; }
  void skip_ws() {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  }
  std::string name() {
    const std::size_t b = i;
    while (i < s.size() &&
           (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '-' || s[i] == '_' || s[i] == ':' || s[i] == '.'))
      ++i;
    if (i == b) fail("expected a name");
    return s.substr(b, i - b);
  }
  std::string decode(const std::string& raw) {
    std::string out;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (raw[k] == '<') fail("'<' in text or attribute");
      if (raw[k] != '&') {
        out += raw[k];
        continue;
      }
      const std::size_t e = raw.find(';', k);
      if (e == std::string::npos) fail("unterminated entity");
      const std::string ent = raw.substr(k + 1, e - k - 1);
      if (ent == "amp") out += '&';
      else if (ent == "lt") out += '<';
      else if (ent == "gt") out += '>';
      else if (ent == "quot") out += '"';
      else if (ent == "apos") out += '\'';
      else if (!ent.empty() && ent[0] == '#') out += '?';
      else fail("unknown entity &" + ent + ";");
      k = e;
    }
    return out;
  }
  void skip_misc() {
    for (;;) {
      skip_ws();
      if (starts("<?")) {
        const auto e = s.find("?>", i);
        if (e == std::string::npos) fail("unterminated <?");
        i = e + 2;
      } else if (starts("<!--")) {
        const auto e = s.find("-->", i);
        if (e == std::string::npos) fail("unterminated comment");
        i = e + 3;
      } else if (starts("<!DOCTYPE") || starts("<!doctype")) {
        const auto e = s.find('>', i);
        i = e + 1;
      } else {
        return;
      }
    }
  }
  std::unique_ptr<XmlElement> element() {
    if (!starts("<")) fail("expected '<'");
    ++i;
    auto el = std::make_unique<XmlElement>();
    el->name = name();
    for (;;) {
      skip_ws();
      if (starts("/>")) {
        i += 2;
        return el;
      }
      if (starts(">")) {
        ++i;
        break;
      }
      const std::string key = name();
      skip_ws();
      if (!starts("=")) fail("expected '=' after attribute " + key);
      ++i;
      skip_ws();
      const char q = i < s.size() ? s[i] : '\0';
      if (q != '"' && q != '\'') fail("unquoted attribute " + key);
      const std::size_t e = s.find(q, i + 1);
      if (e == std::string::npos) fail("unterminated attribute " + key);
      if (el->attrs.count(key)) fail("duplicate attribute " + key);
      el->attrs[key] = decode(s.substr(i + 1, e - i - 1));
      i = e + 1;
    }
    for (;;) {
      if (i >= s.size()) fail("unclosed <" + el->name + ">");
      if (starts("</")) {
        i += 2;
        const std::string closing = name();
        if (closing != el->name) fail("</" + closing + "> closes <" + el->name + ">");
        skip_ws();
        if (!starts(">")) fail("expected '>'");
        ++i;
        return el;
      }
      if (starts("<!--")) {
        skip_misc();
        continue;
      }
      if (starts("<")) {
        el->children.push_back(element());
        continue;
      }
      const std::size_t e = s.find('<', i);
      el->text += decode(s.substr(i, e - i));
      i = e == std::string::npos ? s.size() : e;
    }
  }
};

}  // namespace

bool XmlElement::has_class(const std::string& cls) const {
  std::istringstream in(attr("class"));
  std::string c;
  while (in >> c)
    if (c == cls) return true;
  return false;
}

std::vector<const XmlElement*> XmlElement::find_all(const std::string& n) const {
  std::vector<const XmlElement*> out;
  if (n == "*" || name == n) out.push_back(this);
  for (const auto& c : children)
    for (const auto* d : c->find_all(n)) out.push_back(d);
  return out;
}

std::vector<const XmlElement*> XmlElement::with_class(const std::string& cls) const {
  std::vector<const XmlElement*> out;
  for (const auto* e : find_all("*"))
    if (e->has_class(cls)) out.push_back(e);
  return out;
}

std::string XmlElement::all_text() const {
  std::string t = text;
  for (const auto& c : children) t += c->all_text();
  return t;
}

std::unique_ptr<XmlElement> parse_xml(const std::string& text) {
  Parser p{text};
  p.skip_misc();
  auto root = p.element();
  p.skip_misc();
  if (p.i != text.size()) p.fail("content after the root element");
  return root;
}

}  // namespace kt::test

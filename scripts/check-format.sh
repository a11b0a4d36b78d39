#!/usr/bin/env bash
# Checks that the C++ sources follow .clang-format (what CI runs; it changes nothing).
# Prints each file that clang-format would change, and the number of files and lines;
# exit status 1 when any would change. `scripts/check-format.sh --fix` reformats them in place.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
clang_format="${CLANG_FORMAT:-clang-format}"
command -v "$clang_format" >/dev/null || { echo "check-format: $clang_format not found (apt-get install clang-format)" >&2; exit 2; }
mapfile -t files < <(git ls-files 'src/*.cpp' 'src/*.hpp' 'app/*.cpp' 'app/*.hpp' 'bench/*.cpp' 'bench/*.hpp' \
                                  'tests/*.cpp' 'tests/*.hpp' 'python/*.cpp' 'python/*.hpp')
if [[ "${1:-}" == "--fix" ]]; then
  "$clang_format" -i --style=file "${files[@]}"
  exit 0
fi
changed_files=0
changed_lines=0
for f in "${files[@]}"; do
  n=$("$clang_format" --style=file "$f" | diff "$f" - | grep -c '^<' || true)
  if [[ "$n" -gt 0 ]]; then
    echo "$f: $n line(s) not formatted"
    changed_files=$((changed_files + 1))
    changed_lines=$((changed_lines + n))
  fi
done
echo "check-format: ${#files[@]} files checked, $changed_files would change ($changed_lines lines)"
[[ "$changed_files" -eq 0 ]]

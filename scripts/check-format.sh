#!/bin/sh
# Checks that every C and C++ source of the project is formatted by
# .clang-format (clang-format 14, Debian's clang-format-14). Prints each file
# that differs and exits 1; exits 77 (skipped) without clang-format.
# Usage: scripts/check-format.sh [SOURCE_DIR]   (fix: add -i, see README)
set -u
src=${1:-$(dirname "$0")/..}
fmt=$(command -v clang-format-14 || command -v clang-format || true)
if [ -z "$fmt" ]; then
  echo "clang-format not found (scripts/install-deps.sh installs clang-format-14)" >&2
  exit 77
fi
cd "$src" || exit 1
files=$(find agent bench cli core dds loader monitor record tests world \
  -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.c' \) 2>/dev/null | sort)
# One clang-format for every file (a process per file took minutes on a
# loaded machine); -Werror makes each difference an error naming its file.
out=$(echo "$files" | xargs "$fmt" --style=file --dry-run -Werror 2>&1)
status=$?
bad_files=$(echo "$out" | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' | sort -u)
bad=0
for f in $bad_files; do
  echo "not formatted: $f (run: $fmt -i $f)"
  bad=$((bad + 1))
done
if [ "$status" -ne 0 ] && [ "$bad" -eq 0 ]; then
  echo "$fmt failed (exit $status) without naming an unformatted file:" >&2
  echo "$out" | head -20 >&2
  exit 1
fi
n=$(echo "$files" | wc -w)
if [ "$bad" -ne 0 ]; then
  echo "$bad of $n files differ from .clang-format"
  exit 1
fi
echo "$n files formatted as .clang-format says"

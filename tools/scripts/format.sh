#!/usr/bin/env bash
# Formats glossa's C++ sources with clang-format (style: .clang-format at the top).
#   tools/scripts/format.sh           rewrite every C++ file in place
#   tools/scripts/format.sh --check   change nothing; exit 1 and name each file that is not formatted
#   tools/scripts/format.sh [--check] FILE...   the same for the given files only
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd); cd "${here%/tools*}"  # the checkout: the folder holding tools/
check=0
if [ "${1:-}" = "--check" ]; then check=1; shift; fi
if [ $# -gt 0 ]; then
  files=("$@")
else
  mapfile -t files < <(git ls-files '*.cpp' '*.h' '*.hpp' '*.cc')
fi
[ ${#files[@]} -gt 0 ] || exit 0
if [ $check = 1 ]; then
  clang-format --dry-run --Werror "${files[@]}"
else
  clang-format -i "${files[@]}"
fi

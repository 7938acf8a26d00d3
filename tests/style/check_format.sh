#!/usr/bin/env bash
# CTest's format_test: every C++ file of the repository is as clang-format 14 formats it with the
# repository's .clang-format. Names each file that differs and the command that fixes it.
# Exit 77 (CTest: skipped) with a message when clang-format-14 is not installed.
#   check_format.sh SOURCE_DIR
set -euo pipefail
source_dir=$1
formatter=$(command -v clang-format-14 || true)
if [[ -z "$formatter" ]]; then
  echo "format_test: SKIPPED: clang-format-14 is not installed (Debian: apt-get install clang-format-14; scripts/setup.sh does)"
  exit 77
fi
cd "$source_dir"
failed=0
while IFS= read -r -d '' file; do
  if ! "$formatter" --dry-run --Werror "$file" >/dev/null 2>&1; then
    echo "format_test: $file is not formatted: clang-format-14 -i $file"
    failed=1
  fi
done < <(git ls-files -z -- '*.h' '*.cc' 2>/dev/null || find lib plugins tools tests \( -name '*.h' -o -name '*.cc' \) -print0)
if (( failed == 0 )); then echo "format_test: every C++ file is formatted"; fi
exit $failed

#!/usr/bin/env bash
# Lists the functions longer than a limit (default 80 lines) outside tests, longest first, from
# universal-ctags' start and end lines; prints nothing when none is. Exit 1 if any is listed.
# Usage: tools/long_functions.sh [LIMIT]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
limit="${1:-80}"
command -v ctags >/dev/null || { echo "long_functions: needs universal-ctags (apt-get install universal-ctags)" >&2; exit 2; }
found=$(ctags -x --_xformat="%{end} %n %N %F" --kinds-C++=f --kinds-Python=fm --fields=+ne -R \
          --languages=C++,Python core env models training agent tools 2>/dev/null |
        awk -v limit="$limit" '$1 != "-" { n = $1 - $2 + 1; if (n > limit) print n, $3, $4 ":" $2 }' | sort -rn)
[[ -z "$found" ]] && exit 0
echo "$found"
exit 1

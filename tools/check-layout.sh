#!/usr/bin/env bash
# Checks the source tree's layout rules (run by ctest as `layout`, so CI checks them):
#   - every C++ file is formatted by .clang-format (Debian's clang-format 14);
#   - no line of C++ or CMake over 100 columns;
#   - no C++ source file over 450 lines (a file is read at one sitting, STYLE.md 15);
#   - engine/src keeps at most a dozen files outside its stage folders;
#   - nothing under renders/ or engine/*/record/ includes a planner (CHOMP) header;
#   - includes run one way between the stages: core -> scenario -> plan, track -> record ->
#     sim -> renders -> app (plan and track do not include each other).
# Usage: tools/check-layout.sh [SOURCE_DIR]. Prints every offence; exits 1 if there is one.
set -u
cd "${1:-$(dirname "$0")/..}" || exit 2

status=0
offence() { echo "layout: $*"; status=1; }

mapfile -t cpp < <(find engine sim renders app tests bench python examples \
  \( -name '*.cpp' -o -name '*.h' -o -name '*.h.in' \) -type f 2>/dev/null | sort)
mapfile -t cmake < <(find . -path ./build -prune -o -path './build-*' -prune -o \
  \( -name CMakeLists.txt -o -name '*.cmake' \) -type f -print | sort)

mapfile -t formatted < <(printf '%s\n' "${cpp[@]}" | grep -v '\.h\.in$')
if ! command -v clang-format > /dev/null; then
  offence "clang-format is not installed (tools/install-deps.sh installs it)"
else
  # One process for the whole tree; each unformatted file is named in a warning.
  while IFS= read -r f; do
    offence "$f is not formatted: clang-format -i $f"
  done < <(clang-format --dry-run --style=file "${formatted[@]}" 2>&1 |
           sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: warning: code should be clang-formatted.*/\1/p' | sort -u)
fi

awk 'length > 100 { printf "layout: %s:%d is %d columns (at most 100)\n", FILENAME, FNR, length; bad = 1 }
     END { exit bad }' "${cpp[@]}" "${cmake[@]}" || status=1

awk 'FNR == 451 { printf "layout: %s has more than 450 lines\n", FILENAME; bad = 1 }
     END { exit bad }' "${cpp[@]}" || status=1

loose=$(find engine/src -maxdepth 1 -type f | wc -l)
[ "$loose" -gt 12 ] && offence "engine/src has $loose files outside its stage folders (at most 12)"

planner='#include "(fleetbed/plan/chomp\.h|plan/chomp[a-z_]*\.h|plan/banded_solver\.h)"'
while IFS= read -r hit; do
  offence "$hit includes a planner header"
done < <(grep -rEn "$planner" renders engine/include/fleetbed/record engine/src/record 2>/dev/null)

# Stages: core 0, scenario 1, plan and track 2, record 3, sim 4, renders 5, app 6 (engine's
# rooms by folder, the other modules by top folder); an include of a later stage, or between
# plan and track, is an offence.
while IFS= read -r hit; do
  offence "$hit"
done < <(grep -rEn '^#include "(fleetbed/)?[a-z_]+/' engine/src engine/include sim renders app \
           --include='*.h' --include='*.cpp' 2>/dev/null | awk -F: '
  BEGIN { split("core scenario plan track record sim renders app", n, " ");
          split("0 1 2 2 3 4 5 6", r, " "); for (i in n) stage[n[i]] = r[i] }
  {
    file = $1; inc = $0; sub(/^[^:]*:[0-9]*:/, "", inc)
    if (file ~ /^engine\/(src|include\/fleetbed)\/[a-z_]+\//) {
      from = file; sub(/^engine\/(src|include\/fleetbed)\//, "", from); sub(/\/.*/, "", from)
    } else { from = file; sub(/\/.*/, "", from) }
    to = inc; sub(/^[^"]*"(fleetbed\/)?/, "", to); sub(/\/.*/, "", to)
    if (!(from in stage) || !(to in stage)) next
    if (stage[to] > stage[from] || (stage[from] == 2 && stage[to] == 2 && from != to))
      printf "%s (%s) includes %s: %s\n", file, from, to, inc
  }')

[ $status -eq 0 ] && echo "layout: ${#cpp[@]} C++ files and ${#cmake[@]} CMake files pass"
exit $status

#!/usr/bin/env bash
# Rewrites the key tables of scenarios/README.md from `fleetbed keys`.
# Usage: tools/update-keys-doc.sh [path/to/fleetbed]   (default build/app/fleetbed)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/app/fleetbed}
tables=$(mktemp)
"$bin" keys > "$tables"
python3 - "$tables" <<'PY'
import sys
tables = open(sys.argv[1]).read()
path = "scenarios/README.md"
text = open(path).read()
begin, end = "<!-- keys:begin -->\n", "<!-- keys:end -->"
head, rest = text.split(begin, 1)
_, tail = rest.split(end, 1)
open(path, "w").write(head + begin + tables + end + tail)
PY
rm -f "$tables"
echo "updated scenarios/README.md"

#!/usr/bin/env bash
# Regenerates the generated sections of docs/ (the ones tests check against the command):
# docs/styles.md <- tsun styles --markdown, docs/paint2d.md <- tsun paint2d --reference.
# Usage: tools/regen-docs.sh [path/to/tsun]
set -euo pipefail
cd "$(dirname "$0")/.."
tsun=${1:-build/bin/tsun}
regen() {  # page name command...
  local page=$1 name=$2; shift 2
  local body; body=$("$tsun" "$@"; echo x); body=${body%x}  # keep its trailing newlines
  python3 - "$page" "$name" "$body" <<'PY'
import sys
page, name, body = sys.argv[1:4]
text = open(page).read()
begin, end = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
a, b = text.index(begin) + len(begin), text.index(end)
open(page + ".tmp", "w").write(text[:a] + "\n" + body + text[b:])
PY
  mv "$page.tmp" "$page"
}
regen docs/styles.md styles styles --markdown
regen docs/paint2d.md paint2d paint2d --reference

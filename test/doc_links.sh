#!/usr/bin/env bash
# Every document the tree cites is in the tree: a Markdown path under docs/ (or a Markdown link) in code, config, README or docs names a file that exists. The design lives in
# docs/design.md, not in a card outside the repository.
set -euo pipefail
root=${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}
cd "$root"
bad=0
files=()
while IFS= read -r file; do
    case $file in build*/* | test/fuzz/corpus/*) continue ;; esac
    [ -f "$file" ] && files+=("$file")
done < <(git ls-files 2>/dev/null || find . -type f -not -path './build*' -not -path './.git/*' | sed 's|^\./||')
# One grep over every text file (-I skips binary ones), not a few per file: a tenth of the time.
while IFS=: read -r file line cited; do
    cited=${cited#](}
    target=$cited
    [[ $cited == docs/* ]] || target=$(dirname "$file")/$cited
    if [ ! -f "$target" ] && [ ! -f "$cited" ]; then
        echo "doc_links: $file:$line cites $cited, which is not in the tree" >&2
        bad=1
    fi
done < <(grep -IHnoE '(docs/[A-Za-z0-9_/-]+\.md|\]\([A-Za-z0-9_./-]+\.md)' -- "${files[@]}" || true)
if grep -IHnw "DESIGN\.md" -- "${files[@]}" >/dev/null; then
    grep -IHnw "DESIGN\.md" -- "${files[@]}" | sed "s|^|doc_links: |; s|$| (the design is docs/design.md)|" >&2
    bad=1
fi
[ "$bad" -eq 0 ] && echo "doc_links: every cited document is in the tree"
exit "$bad"

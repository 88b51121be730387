#!/usr/bin/env bash
# Every document the tree cites is in the tree: a Markdown path under docs/ (or a Markdown link) in code, config, README or docs names a file that exists. The design lives in
# docs/design.md, not in a card outside the repository.
set -euo pipefail
root=${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}
cd "$root"
bad=0
files=$(git ls-files 2>/dev/null || find . -type f -not -path './build*' -not -path './.git/*')
while IFS= read -r file; do
    case $file in build*/* | test/fuzz/corpus/*) continue ;; esac
    [ -f "$file" ] || continue
    grep -Iq . "$file" 2>/dev/null || continue
    dir=$(dirname "$file")
    while IFS=: read -r line cited; do
        target=$cited
        [[ $cited == docs/* ]] || target=$dir/$cited
        if [ ! -f "$target" ] && [ ! -f "$cited" ]; then
            echo "doc_links: $file:$line cites $cited, which is not in the tree" >&2
            bad=1
        fi
    done < <(grep -noE '(docs/[A-Za-z0-9_/-]+\.md|\]\([A-Za-z0-9_./-]+\.md)' "$file" | sed -E 's/\]\(//' || true)
    if grep -nw "DESIGN\.md" "$file" >/dev/null 2>&1; then
        grep -nw "DESIGN\.md" "$file" | sed "s|^|doc_links: $file:|; s|$| (the design is docs/design.md)|" >&2
        bad=1
    fi
done <<<"$files"
[ "$bad" -eq 0 ] && echo "doc_links: every cited document is in the tree"
exit "$bad"

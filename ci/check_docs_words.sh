#!/usr/bin/env bash
# The documents speak of the program alone: no commit hashes (a reader has no use for them
# and they go stale with a rebase), and no words about how the work on it was organised.
# History belongs in CHANGELOG.md and docs/experiments.md, dated, and even there without
# hashes. Prints each offending line and exits 1 if any.
# Usage: check_docs_words.sh SOURCE_DIR
set -euo pipefail

readonly source_dir=$1
cd "$source_dir"

documents=(README.md CHANGELOG.md docs/*.md)
# whole words only: "rounding", "background" and "round trip" are the program's own words
readonly organisation='\b(sessions?|this round|last round|previous round|lent|issues? [0-9]+|the issue|spec-notes)\b'
# 7 to 40 hex digits with at least one digit and one letter: a commit's abbreviation
readonly commit_hash='\b(?=[0-9a-f]*[0-9])(?=[0-9a-f]*[a-f])[0-9a-f]{7,40}\b'

status=0
if grep -nPi "$organisation" "${documents[@]}"; then
    echo "check_docs_words: the lines above speak of how the work was organised" >&2
    status=1
fi
if grep -nP "$commit_hash" "${documents[@]}"; then
    echo "check_docs_words: the lines above name commits" >&2
    status=1
fi
((status == 0)) && echo "check_docs_words: ${#documents[@]} documents speak of the program alone"
exit "$status"

#!/usr/bin/env bash
# The commands of the README and of the user documents (docs/usage.md,
# docs/scene-format.md), run as a reader would run them, so that the docs cannot drift
# from the program: every `build/raycaster` line of their sh blocks that renders headless
# or lists devices runs from a folder where build/ is this build and scenes/ the source's,
# and must exit 0 and write the image it names; every json block must load as a scene
# file and render. Not run: the window (no display here; viewer_* test it under Xvfb),
# the installers (ci/*.sh), and the benchmarks (minutes each; bench/ runs them).
# Usage: readme_commands_test.sh SOURCE_DIR RAYCASTER_BINARY
set -euo pipefail

readonly source_dir=$1 binary=$2
readonly documents=("$source_dir/README.md" "$source_dir/docs/usage.md" "$source_dir/docs/scene-format.md")
fail() { echo "readme_commands_test: FAIL: $*" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/build"
ln -s "$binary" "$work/build/raycaster"
ln -s "$source_dir/scenes" "$work/scenes"

# the documents' fenced blocks of one language, each line prefixed by its block's number
blocks_of() {
    awk -v lang="$1" '/^```/ { if (inside) { inside = 0 } else if ($0 == "```" lang) { inside = 1; ++n } ; next }
                      inside { print n "\t" $0 }' "${documents[@]}"
}

ran=0
while IFS=$'\t' read -r _ line; do
    command=${line%%#*} # the comment after the command
    command=${command%"${command##*[![:space:]]}"}
    [[ $command == build/raycaster* ]] || continue
    [[ $command == *--headless* || $command == *--list-devices* ]] || continue
    [[ $command != *"&&"* ]] || continue # a generator, then the window
    output=""
    [[ $command =~ --output\ ([^ ]+) ]] && output=${BASH_REMATCH[1]}
    (cd "$work" && eval "$command") >"$work/out.log" 2>&1 ||
        fail "\`$command\` exited $?: $(tail -5 "$work/out.log")"
    if [[ -n $output ]]; then
        [[ -s $work/$output || -s $output ]] || fail "\`$command\` wrote no $output"
    fi
    echo "readme_commands_test: ran \`$command\`"
    ran=$((ran + 1))
done < <(blocks_of sh)
((ran >= 10)) || fail "only $ran commands found in the documents' sh blocks"

scenes=0
while IFS= read -r n; do
    blocks_of json | awk -F'\t' -v n="$n" '$1 == n { print substr($0, index($0, "\t") + 1) }' \
        >"$work/scene-$n.json"
    "$binary" --headless --scene "$work/scene-$n.json" --width 64 --height 64 \
        --output "$work/scene-$n.bmp" >/dev/null 2>"$work/scene.log" ||
        fail "the documents' json block $n is no scene file: $(cat "$work/scene.log")"
    scenes=$((scenes + 1))
done < <(blocks_of json | cut -f1 | sort -un)
((scenes >= 1)) || fail "no json block in the documents"
echo "readme_commands_test: $ran commands and $scenes scene file(s) of the documents work"

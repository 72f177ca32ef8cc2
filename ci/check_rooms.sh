#!/usr/bin/env bash
# Which room of host/ may include which (the table below): a lower room never
# includes a higher one, host/ never includes app/ or viewer/, and the reference shares no
# code with the kernels. Prints each include that breaks the table; exit 1 if any does.
# Usage: ci/check_rooms.sh [source root]
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"

# room: the rooms (and shared headers) its files may include besides their own.
declare -A may_use=(
  [host]=""
  [host/image]="host"
  [host/scene]="host host/image"
  [host/reference]="host host/image host/scene"
  [host/opencl]="host kernels/raycaster_types.h"
  [host/tiles]="host host/scene kernels/raycaster_types.h"
  [host/accel]="host host/scene kernels/raycaster_types.h"
  [host/render]="host host/image host/scene host/opencl host/tiles host/accel kernels/raycaster_types.h"
)

# The room of a path: host/scene for host/scene/x.h, host for host/x.h.
room_of() {
  local dir
  dir=$(dirname "$1")
  case "$dir" in host/*/*) dir=${dir%/*} ;; esac
  echo "$dir"
}

allowed() { # allowed <room> <included path>
  local room=$1 included=$2 target
  target=$(room_of "$included")
  [[ "$target" == "$room" ]] && return 0
  for entry in ${may_use[$room]}; do
    [[ "$entry" == "$target" || "$entry" == "$included" ]] && return 0
  done
  return 1
}

broken=0
while IFS= read -r file; do
  room=$(room_of "$file")
  if [[ -z "${may_use[$room]+set}" ]]; then
    echo "check_rooms: $file is in $room, which the table does not name"
    broken=1
    continue
  fi
  while IFS= read -r included; do
    if ! allowed "$room" "$included"; then
      echo "check_rooms: $file ($room) includes $included"
      broken=1
    fi
  done < <(sed -n 's/^#include "\(\(host\|kernels\|app\|viewer\)\/[^"]*\)".*/\1/p' "$file")
done < <(find host -name '*.h' -o -name '*.cpp' | sort)
if (( broken )); then
  exit 1
fi
echo "check_rooms: every include of host/ stays in its room or below"

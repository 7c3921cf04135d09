#!/usr/bin/env bash
# Checks the dependency direction inside core/: a file may include core headers only from its own
# folder and the folders listed for it below (docs/architecture.md). Run by ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
declare -A allowed=(
  [util]=""
  [geometry]="util"
  [harmonic]="util geometry"
  [coordinates]="util geometry harmonic"
  [deform]="util geometry coordinates harmonic"
  [io]="util geometry"
  [cagegen]="util geometry io"
  [scene]="util geometry coordinates deform io cagegen"
)
status=0
for file in $(find core -name '*.cpp' -o -name '*.h'); do
  folder=$(echo "$file" | cut -d/ -f2)
  if [ -z "${allowed[$folder]+set}" ]; then
    echo "check_core_layers: $file is in no known core folder"
    status=1
    continue
  fi
  for target in $(grep -o '#include "core/[a-z_]*/' "$file" | cut -d/ -f2 | sort -u); do
    [ "$target" = "$folder" ] && continue
    case " ${allowed[$folder]} " in
      *" $target "*) ;;
      *) echo "check_core_layers: $file (core/$folder) includes core/$target"; status=1 ;;
    esac
  done
  if grep -q '#include "\(render\|ui\|app\)/' "$file"; then
    echo "check_core_layers: $file includes a header of render/, ui/ or app/"
    status=1
  fi
done
[ $status -eq 0 ] && echo "check_core_layers: core/ folders follow their dependency order"
exit $status

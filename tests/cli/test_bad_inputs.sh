#!/usr/bin/env bash
# The bad-input catalogue (tests/bad_inputs/cases.txt): every case exits with code 2, its message names the input
# and matches the case's pattern (line or key, what was expected), it neither crashes nor hangs, and no run folder
# is left behind (none at all, so none that looks complete).
#   test_bad_inputs.sh MPSLAB SOURCE_DIR [TIMEOUT_SECONDS]
set -u
mpslab=$(realpath "$1")
src=$(realpath "$2")
limit=${3:-60}
cases=$src/tests/bad_inputs
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
count=0
trim() { local s=$1; s=${s#"${s%%[![:space:]]*}"}; printf '%s' "${s%"${s##*[![:space:]]}"}"; }
while IFS= read -r line || [ -n "$line" ]; do
  [[ -z "${line//[[:space:]]/}" || "$line" =~ ^[[:space:]]*# ]] && continue
  IFS='|' read -r file extra names pattern <<<"$line"
  file=$(trim "$file"); extra=$(trim "$extra"); names=$(trim "$names"); pattern=$(trim "$pattern")
  count=$((count + 1))
  rm -rf "$work/scratch" && mkdir -p "$work/scratch" && : >"$work/scratch/plain_file" &&
    ln -s "$work/scratch/no_such_folder" "$work/scratch/dangling_link"
  out=$work/run-$count
  read -r -a args <<<"${extra//@WORK@/$work/scratch}"
  cmd=("$mpslab" run)
  [ "$file" != "-" ] && cmd+=("$cases/$file")
  cmd+=("${args[@]}")
  [[ " ${args[*]} " == *" --out "* || " ${args[*]} " == *" --resume "* ]] || cmd+=(--out "$out")
  message=$(cd "$work" && timeout -k 5 "$limit" "${cmd[@]}" 2>&1)
  rc=$?
  problems=()
  if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then problems+=("hung (killed after $limit s)")
  elif [ "$rc" -ge 128 ]; then problems+=("crashed (exit $rc)")
  elif [ "$rc" -ne 2 ]; then problems+=("exit $rc, expected 2"); fi
  grep -qE 'terminate called|AddressSanitizer|runtime error:|Segmentation|Aborted' <<<"$message" &&
    problems+=("crash or sanitizer report in the output")
  grep -q '^error: ' <<<"$message" || problems+=("no 'error: ' line")
  grep -qF -- "$names" <<<"$message" || problems+=("message does not name '$names'")
  grep -qE -- "$pattern" <<<"$message" || problems+=("message does not match /$pattern/")
  [ -e "$out" ] && problems+=("left a run folder $out")
  if grep -rqs '"status": "completed"' "$work" --include=summary.json; then
    problems+=("wrote a summary.json that says completed")
  fi
  rm -rf "$out"
  if [ ${#problems[@]} -eq 0 ]; then
    echo "ok: $file $extra"
  else
    fail=1
    echo "FAILED: $file $extra"
    for p in "${problems[@]}"; do echo "    $p"; done
    sed 's/^/    | /' <<<"$message"
  fi
done <"$cases/cases.txt"
if [ "$count" -lt 150 ]; then
  echo "FAILED: only $count cases in the catalogue, expected at least 150"
  fail=1
fi
echo "$count bad-input cases, $([ $fail -eq 0 ] && echo 'all passed' || echo 'some FAILED')"
exit $fail

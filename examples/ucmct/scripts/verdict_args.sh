# Sourced by scripts/run_example.sh, seed_ensemble.sh and creep_rupture.sh: the creep-signature
# checker's arguments for a UCMCT run directory, so that every script judges a run alike
# (theory §7.2; docs/creep_signature.md). Each function fills a bash array.
#   ucmct_columns DIR       columns: the history's columns; the hold start as summary.json
#                           counts it (creep.load_on_tol, creep.static_ratio); the quasi-static
#                           part (R_u <= 1e-3, kappa above kappa.hold_min) when the history
#                           records kappa; trends per MPa (stresses in Pa)
#   ucmct_per_run DIR       per_run: theory §7.2.1 for DIR's stages (stages.csv): primary and
#                           no failure in the holds, secondary in all, tertiary, failure, crack
#                           burst and damage-strain coupling in the last stage
#   ucmct_below DIR RATIO   below: "no-tertiary:IDS" for the stages under RATIO x sigma_peak
#                           (theory §7.2.2 (iv)); empty when there is none
# A value summary.json lacks (a run older than its key) falls back to the default, saying so.

ucmct_value() {  # ucmct_value FILE KEY: the number of "KEY": in summary.json (one line a key)
  sed -n "s/^ *\"$2\": \([-0-9.eE+]*\),\{0,1\}$/\1/p" "$1" | head -n 1
}

ucmct_setting() {  # ucmct_setting DIR KEY DEFAULT
  local v
  v="$(ucmct_value "$1/summary.json" "$2")"
  [ -n "$v" ] || { echo "verdict_args: $2 not in $1/summary.json; using $3" >&2; v="$3"; }
  echo "$v"
}

ucmct_columns() {
  local dir="$1" floor
  columns=(--time t_lab_h --strain axial_strain --stress axial_stress_Pa
           --stress-target stress_target_Pa --cracks cracks_total --failure-column failed
           --unbalanced unbalanced_ratio --stress-per-mpa 1e6
           --hold-tolerance "$(ucmct_setting "$dir" load_on_tol 0.005)"
           --static-ratio "$(ucmct_setting "$dir" static_ratio 1e-5)")
  if head -n 1 "$dir/history.csv" | tr ',' '\n' | grep -qx kappa; then
    floor="$(ucmct_value "$dir/summary.json" hold_min)"
    [ -n "$floor" ] || floor="$(ucmct_value "$dir/summary.json" kappa_min)"  # before [kappa]
    if [ -n "$floor" ]; then
      columns+=(--kappa kappa --kappa-floor "$floor")
    else
      echo "verdict_args: no kappa floor in $dir/summary.json: kappa not judged" >&2
    fi
  fi
}

ucmct_per_run() {
  local n last
  n=$(( $(wc -l < "$1/stages.csv") - 1 ))
  last=$((n - 1))
  per_run=(--require secondary:all --require tertiary:$last --require failure:$last
           --require crack-burst:$last --require damage-correlation:$last)
  if [ "$last" -ge 1 ]; then
    local holds=0
    [ "$last" -eq 1 ] || holds="0-$((last - 1))"
    per_run=(--require primary:$holds --require no-failure:$holds "${per_run[@]}")
  fi
}

ucmct_below() {  # stages.csv: stage,stress_ratio,...
  local ids
  ids="$(awk -F, -v r="$2" 'NR > 1 && $2 + 0 < r - 1e-9 { printf "%s%s", s, $1; s = "," }' "$1/stages.csv")"
  below=()
  [ -z "$ids" ] || below=(--require "no-tertiary:$ids")
}

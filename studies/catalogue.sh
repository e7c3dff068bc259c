#!/usr/bin/env bash
# Prints the study catalogue, studies/README.md (Makefile.studies writes it):
# studies/catalogue-head.md (keys, summary and findings, written by hand from
# the results), then from the study files' header comments and the committed
# results in studies/results/: for each study its question, the command, a
# compact table (from errors.csv), its least-squares rates (from fits.csv)
# and its convergence plot.
#   studies/catalogue.sh > studies/README.md
set -euo pipefail
cd "$(dirname "$0")/.."
R=studies/results
compact() {  # $1 = results dir, $2 = headline norm column
  awk -F, -v norm="$2" '
    NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i
              printf "| h | ε | κ'"'"'/ε | cfl | τ | h/ε² | ε/√τ | N | neighbours | steps | CPU s | %s |\n", norm
              print "|---|---|---|---|---|---|---|---|---|---|---|---|"; next }
    function g(k, f) { v = $c[k]; return v == "" ? "–" : sprintf(f, v) }
    { if ($c["status"] == "ok")
        printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", g("h","%.4g"), g("eps","%.4g"), g("kappa_over_eps","%.3g"), g("cfl","%.3g"), g("tau","%.3g"), g("h_over_eps2","%.3g"), g("eps_over_sqrt_tau","%.3g"), $c["N"], g("mean_neighbours","%.3g"), $c["steps"], g("cpu_seconds","%.3g"), g(norm,"%.4g")
      else
        printf "| %s | %s | %s | %s | %s | %s | %s | **%s** at step %s | | | | |\n", g("h","%.4g"), g("eps","%.4g"), g("kappa_over_eps","%.3g"), g("cfl","%.3g"), g("tau","%.3g"), g("h_over_eps2","%.3g"), g("eps_over_sqrt_tau","%.3g"), $c["status"], $c["unstable_step"] }
  ' "$1/errors.csv"
}
rates() {  # $1 = results dir, $2 = headline norm: its rates and those of L2
  awk -F, -v norm="$2" 'NR == 1 || ($1 != norm && $1 != "L2") { next } { k = $1 "," $2; if (!(k in s)) order[++n] = k; s[k] = $3; c[k] = $4 }
    END { for (i = 1; i <= n; i++) { split(order[i], p, ","); a = p[2] == "eps" ? "ε" : p[2] == "kappa_ratio" ? "κ'"'"'/ε" : p[2]
            if (s[order[i]] != "") printf "%s%s vs %s %.3g ± %.2g", (i > 1 ? "; " : ""), p[1], a, s[order[i]], c[order[i]] } }' "$1/fits.csv"
}
cat studies/catalogue-head.md
for f in studies/*.toml; do
  name=$(basename "$f" .toml)
  d=$R/$name
  [ -f "$d/errors.csv" ] || continue
  title=$(sed -n '1s/^### //p' "$d/table.md")
  regime=$(grep -m1 -E '^(regime|one-parameter|stability map)' "$d/table.md")
  norm=$(sed -n 's/^norm = "\(.*\)"/\1/p' "$f"); norm=${norm:-L1}
  echo "### $name"
  echo
  sed -n '/^#/!q; s/^# \{0,1\}//p' "$f" | sed -n '/^Question/,$p' | awk 'BEGIN{p=1} /^$/{p=0} p' | sed 's/^Question:/**Question:**/'
  echo
  rel=${d#studies/}  # links relative to studies/README.md
  if [ -f "$d/stability-map.png" ] || grep -q '^stability map:' "$d/table.md"; then
    # A stability map: its grid (from table.md) and its plot; no rate.
    echo "\`make -f Makefile.studies $name\` (or \`build/cli/sphconv sweep $f --out $d\`) — $title; $regime."
    echo "Full table: [$rel/table.md]($rel/table.md); plot: [stability map]($rel/stability-map.png)."
    echo
    sed -n '/^| [^|]* \\ [^|]* |/,/^$/p' "$d/table.md"
    echo "![$name: stability map]($rel/stability-map.png)"
    echo
    continue
  fi
  plots="[convergence]($rel/convergence.png), [diagnostics]($rel/diagnostics.png)"
  for p in profile map; do [ -f "$d/$p.png" ] && plots="$plots, [$p]($rel/$p.png)"; done
  echo "\`make -f Makefile.studies $name\` (or \`build/cli/sphconv sweep $f --out $d\`) — $title; $regime."
  echo "Full table: [$rel/table.md]($rel/table.md); plots: $plots."
  echo
  compact "$d" "$norm"
  echo
  r=$(rates "$d" "$norm")
  if [ -n "$r" ]; then echo "Least-squares rates (± 95% CI): $r."
  elif grep -q '^one-parameter' "$d/table.md"; then echo "No rate: a one-parameter sweep is not a refinement path."
  else echo "No rate: fewer than two points above round-off."; fi
  echo
  echo "![$name: error against h and ε]($rel/convergence.png)"
  echo
done
# The work–precision problems: each one's table (written by `sphconv
# work-precision` from its member studies) and plot.
wp=$(ls $R/wp-*.md 2>/dev/null || true)
if [ -n "$wp" ]; then
  echo "## Work–precision"
  echo
  echo "One table and plot per problem, from the studies \`wp-PROBLEM-SETTING\` above (docs/work-precision.md)."
  echo
  for t in $wp; do
    p=$(basename "$t" .md)
    echo "### $p"
    echo
    sed -n '1s/^### /**/p' "$t" | sed 's/$/**/'
    echo
    sed -n '2,$p' "$t"
    echo
    echo "![$p: error against solver CPU seconds](results/$p.png)"
    echo
  done
fi

#!/usr/bin/env bash
# What bonds with values of their own cost (a bond list's k_n, k_s, strengths; docs/performance.md):
# the benchmark's plate and block run with every bond given values of its own, equal to its
# interface's (the same forces, read per bond), against the same build without, interleaved:
#
#   bench/bond_values.sh [BUILD_DIR] [PAIRS]
#
# prints compare_speed.sh's table; "new / old" is the cost of own values.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
pairs=${2:-3}
bench=$(cd "$build/bench" && pwd)/kolsky_bench
wrap=$(mktemp -d)
printf '#!/usr/bin/env bash\nexec %q --own-bond-values "$@"\n' "$bench" > "$wrap/own_values_bench"
chmod +x "$wrap/own_values_bench"
"$here/compare_speed.sh" "$bench" "$wrap/own_values_bench" "$pairs"
rm -rf "$wrap"

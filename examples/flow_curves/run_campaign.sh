#!/usr/bin/env bash
# Continue the flow-curve campaign for a wall-time budget (default 2h):
#   bash examples/flow_curves/run_campaign.sh [budget] [jobs]      e.g. 1:30:00 2
# Points run one rank each (--np 0), two at a time by default, niced, from a frozen copy of the plugin;
# each checkpoints itself into examples/flow_curves/results/campaign/<tag>/ and resumes there on the next
# invocation, on this machine or another. ONLY='I0.01_P2_N4000,I0.001_*' runs just the points whose tags
# match (shell patterns), the rest later. Progress every minute: points done, strain and error bars of the
# running points, budget left. Then: python3 -m granular_wet.campaign report (tables and figures).
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
exec bash "$HERE/../../tools/run_sweep.sh" "${GRID:-$HERE/campaign.json}" "$HERE/in.flow_point" "${OUT:-$HERE/results/campaign}" 2 "$@"

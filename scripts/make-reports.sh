#!/usr/bin/env bash
# Regenerates every published report in doc/reports/ from the committed
# tree: refuses a tree with uncommitted changes, builds, and runs each
# report's command (each page names the binary's --version: program,
# commit, deal.II).  About 45 minutes on 2 cores.
#   scripts/make-reports.sh
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ -n $(git status --porcelain --untracked-files=no) ]]; then
  echo "make-reports: the tree has uncommitted changes; commit them first," \
       "so that the pages name the code they come from." >&2
  exit 1
fi
scripts/setup.sh >/dev/null
version=$(build/spheroid --version)
if [[ $version == *uncommitted* ]]; then
  echo "make-reports: build/spheroid says '$version'" >&2
  exit 1
fi
echo "$version"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
reports=doc/reports

scripts/report-compare.py --out $reports/compare
scripts/report-work-precision.py --refinements 1,2,3 --time-steps 1,0.5,0.25 \
  --out $reports/work-precision-solid
scripts/report-work-precision.py --prm prm/paper-solid-slow-release.prm \
  --prm prm/paper-fluid-slow-release.prm --refinements 1,2 --time-steps 1,0.5 \
  --out $reports/work-precision
scripts/report-stability.py --out $reports/stability
scripts/report-fit.py --out $reports/fit
scripts/report-fusion.py --ranks 2 --out $reports/fusion

# The fluid's cases where the ambient medium pulled on the plate, again
# with an ambient medium 100 times thinner.
ambient=$(mktemp --suffix=.prm)
trap 'rm -f "$ambient"' EXIT
printf 'subsection Fluid solver\n  set Ambient viscosity = 1e-2\nend\n' >"$ambient"
scripts/report-stability.py --models fluid \
  --cases "speed=300um/s,stiff corner,elastic corner,base" --extra "$ambient" \
  --out $reports/stability/ambient-1e-2

# The runs' own statistics stay out of the repository.
find $reports -type d -name runs -prune -exec rm -rf {} +
echo "reports written to $reports/ by $version"

#!/usr/bin/env bash
# A study end to end: install what is missing, then studies/__main__.py's run (validate, restore,
# build the beds, run the table with yade-batch, check, report to results/reports/STUDY/).
#   ./run_all.sh                          the quick study (Case 5, six P+; minutes)
#   ./run_all.sh STUDY [--jobs N] [--results DIR]     /usr/bin/python3 -m studies list: every study
#   ./run_all.sh STUDY --from-reference   run only what the committed reference results lack
#   ./run_all.sh STUDY --figures-only     the report from reference/, read in place: nothing run or copied
#   ./run_all.sh STUDY --scheduler slurm [--partition P] [--account A] [--time T] [--threads N] [--mem M]
#                [--signal-lead S] [--dry-run] [--wait]    submit beds, runs and report (studies/slurm.py)
# Safe to re-run: built beds and complete runs are skipped. Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")"
study=""; scheduler=local; args=()
while [ $# -gt 0 ]; do     # options in any order around the study's name
  case "$1" in
    --scheduler) scheduler=${2:?--scheduler needs local or slurm}; shift 2 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    --jobs|--results|--partition|--account|--time|--threads|--mem|--signal-lead) args+=("$1" "${2:?$1 needs a value}"); shift 2 ;;
    -*) args+=("$1"); shift ;;
    *) if [ -z "$study" ]; then study=$1; else args+=("$1"); fi; shift ;;
  esac
done
study=${study:-quick}
case "$scheduler" in
  local) command=run ;;
  slurm) command=slurm ;;
  *) echo "run_all.sh: scheduler '$scheduler' not allowed (allowed: local, slurm)" >&2; exit 2 ;;
esac
tools/install.sh
export PYTHONPATH="$PWD${PYTHONPATH:+:$PYTHONPATH}"
exec /usr/bin/python3 -m studies "$command" "$study" "${args[@]}"

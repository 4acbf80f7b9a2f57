#!/usr/bin/env bash
# Set up (first time) and open the workbook in JupyterLab, serving the whole repository, so that
# notebooks/, data/ and exports/ are all reachable in the file browser.
# The student works on copies: the course's notebooks/ are copied into my-notebooks/ (ignored by
# git; scripts/my_notebooks.py: new and updated notebooks copied, a saved copy never overwritten),
# and a notebook or the folder of notebooks/ opens as its copy there, so that running and saving
# never changes a tracked file and `git pull` never conflicts.
#   bash scripts/workbook.sh                                    my-notebooks/00_overview.ipynb
#   bash scripts/workbook.sh notebooks/06_lifting_start.ipynb   my-notebooks/06_lifting_start.ipynb
#   bash scripts/workbook.sh notebooks                          my-notebooks/, in the file browser
#   bash scripts/workbook.sh --no-browser --port=8899           options go to JupyterLab as they are
# A notebook or folder outside the repository is served from its own folder. With your own
# --ServerApp.root_dir (or --notebook-dir) nothing is opened for you.
set -euo pipefail
here=$PWD
cd "$(dirname "$0")/.."
root=$(pwd -P)
# small matrices: BLAS threads only contend for the two cores (expm 9x9: 0.02 ms vs 7 ms)
export OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1} OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}

target="" own_root=0 value_next=0 args=()
for a in "$@"; do
  if [ "$value_next" = 1 ]; then value_next=0; args+=("$a"); continue; fi
  case $a in
    --ServerApp.root_dir=* | --notebook-dir=* | --ServerApp.notebook_dir=*)
      own_root=1; args+=("$a") ;;
    --ServerApp.root_dir | --notebook-dir | --ServerApp.notebook_dir)
      own_root=1; value_next=1; args+=("$a") ;;
    -*) args+=("$a") ;;
    *)
      case $a in /*) p=$a ;; *) p=$here/$a ;; esac
      if [ -z "$target" ] && [ -d "$p" ]; then
        target=$(cd "$p" && pwd -P)
      elif [ -z "$target" ] && [ -f "$p" ]; then
        target=$(cd "$(dirname "$p")" && pwd -P)/$(basename "$p")
      elif [ -z "$target" ] && case $a in *.ipynb | */*) true ;; *) false ;; esac; then
        echo "workbook: no such notebook or folder: $a" >&2; exit 2
      else
        args+=("$a")  # the value of an option given as --option value
      fi ;;
  esac
done

bash scripts/setup.sh
"${CRANE_VENV:-.venv}/bin/python" scripts/my_notebooks.py notebooks my-notebooks

open=()
if [ -z "$target" ] && [ "$own_root" = 0 ]; then
  target=$root/my-notebooks/00_overview.ipynb
fi
# the course's notebooks open as the student's copies
case $target in
  "$root/notebooks") target=$root/my-notebooks ;;
  "$root"/notebooks/*.ipynb) target=$root/my-notebooks/${target#"$root/notebooks/"} ;;
esac
if [ -n "$target" ]; then
  case $target in
    "$root" | "$root"/*)
      if [ "$own_root" = 0 ]; then
        open+=(--ServerApp.root_dir="$root")
        if [ -d "$target" ]; then
          # a folder: the server still serves the repository; JupyterLab starts in that folder
          open+=(--LabApp.default_url="/lab/tree${target#"$root"}")
        else
          open+=("$target")
        fi
      else
        open+=("$target")
      fi ;;
    *) open+=("$target") ;;  # outside the repository: JupyterLab serves its folder
  esac
fi
# JupyterLab refuses to run as root (containers, CI) unless told it may
[ "$(id -u)" = 0 ] && open+=(--allow-root)
exec "${CRANE_VENV:-.venv}/bin/jupyter" lab ${open[@]+"${open[@]}"} ${args[@]+"${args[@]}"}

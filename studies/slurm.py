"""A study on a SLURM cluster: bed and run array jobs, then the report.

    ./run_all.sh STUDY --scheduler slurm [--results DIR] [--partition NAME] [--account NAME]
                 [--time HH:MM:SS] [--threads N] [--mem SIZE] [--signal-lead S] [--dry-run] [--wait]
    (or /usr/bin/python3 -m studies slurm STUDY with the same options)

Submits, with sbatch, from the results' slurm folder (<results>/slurm/<study>/):
- the beds the study's incomplete runs need, as one array job (a task per bed);
- the incomplete runs, as one array job per bed (a task per table line), each task held
  until its own bed's task has ended well (``afterok:JOB_TASK``; ``--kill-on-invalid-dep``
  cancels the runs of a bed that failed); every task runs yade_scripts/flow_run.py through
  tools/yade-job, exactly as yade-batch does (same script, environment, no YADE servers);
- the report, after every run array has ended however it ended (``afterany``): the run check
  and the study's report, so the report names the runs that failed; its exit status is
  run_all.sh's.
Every task runs under tools/slurm-task with ``--requeue --signal=B:USR1@LEAD``: before
the time limit the task is told to stop at its next checkpoint and requeues itself, and the
requeued task resumes (yade_scripts/preemption.py); complete beds and runs are skipped, so
submitting again is safe. Prints the job ids and exits; ``--wait`` waits for the report and
returns its exit status. A task's defaults (time, threads, memory, warning) are the largest of
the study's bed sets' resources (store/setups.py). With more than one thread a run is not
bitwise reproducible.
"""
import argparse
import os
import re
import shlex
import subprocess
import sys

from store import paths, results, setups
from studies import pipeline

REPO = paths.REPO
TASK = os.path.join(REPO, "tools", "slurm-task")
YADE_JOB = os.path.join(REPO, "tools", "yade-job")
ANALYSIS_TIME = "00:30:00"
TIME = re.compile(r"^(\d+-)?\d{1,3}(:\d{2}){0,2}$")


def resources(study):
    """The largest of the study's bed sets' task resources: (time, threads, signal lead, memory)."""
    sets = [setups.bedset(b).resources for b in study.bedsets()] or [setups.Resources()]
    seconds = lambda t: sum(int(x) * 60 ** k for k, x in enumerate(reversed(t.split(":"))))   # noqa: E731
    mem = lambda m: float(m[:-1]) * 1024 ** "KMGT".index(m[-1]) if m[-1] in "KMGT" else float(m)   # noqa: E731
    return (max((r.time for r in sets), key=seconds), max(r.threads for r in sets), max(r.signal_lead_s for r in sets),
            max((r.mem for r in sets), key=mem))


def add_options(p):
    """The SLURM options, on an argparse parser (run_all.sh --scheduler slurm and studies slurm share them)."""
    p.add_argument("--partition", help="the partition to submit to (default: the cluster's)")
    p.add_argument("--account", help="the account to charge (default: the user's)")
    p.add_argument("--time", help="time limit of a bed or run task, [D-]HH:MM:SS (default: the bed sets')")
    p.add_argument("--threads", type=int,
                   help="OpenMP threads per task (default: the bed sets'); more than 1: not bitwise reproducible")
    p.add_argument("--mem", help="memory per task, as sbatch takes it (default: the bed sets')")
    p.add_argument("--signal-lead", type=int, help="seconds of warning before the time limit, more than a "
                   "checkpoint interval of a run takes (default: the bed sets')")
    p.add_argument("--dry-run", action="store_true", help="print the sbatch commands and scripts, submit nothing")
    p.add_argument("--wait", action="store_true", help="wait for the analysis job and return its exit status")
    return p


def options(study, argv):
    """The parsed SLURM options of ``argv`` (with --results) for ``study``, completed by resolve()."""
    p = argparse.ArgumentParser(prog="run_all.sh STUDY --scheduler slurm", description=__doc__.split("\n")[0])
    p.add_argument("--results", default="results")
    return resolve(study, add_options(p).parse_args(argv))


def resolve(study, a):
    """The options ``a`` with the study and each default the bed sets give; ValueError names a bad one."""
    a.study = study
    time, threads, lead, mem = resources(study)
    a.time = a.time or time
    a.threads = threads if a.threads is None else a.threads
    a.signal_lead = lead if a.signal_lead is None else a.signal_lead
    a.mem = a.mem or mem
    for name, ok, allowed in (("time", TIME.match(a.time), "[D-]HH:MM:SS, MM or MM:SS"), ("threads", a.threads >= 1, ">= 1"),
                              ("mem", re.match(r"^\d+[KMGT]?$", a.mem), "a number with K, M, G or T"),
                              ("signal-lead", 10 <= a.signal_lead <= 65535, "10 to 65535 seconds")):
        if not ok:
            raise ValueError(f"{name}: {getattr(a, name.replace('-', '_'))!r} not allowed ({allowed})")
    return a


def batch_script(lines, array_file=None):
    """A batch script's body: the shell lines, each task's argument read from ``array_file``."""
    head = ["#!/usr/bin/env bash", "set -euo pipefail", f"cd {shlex.quote(REPO)}"]
    if array_file:
        head.append(f'ARG=$(sed -n "$((SLURM_ARRAY_TASK_ID + 1))p" {shlex.quote(array_file)})')
    return "\n".join(head + lines) + "\n"


def sbatch_args(a, name, log_dir, array=None, task=True):
    args = ["--parsable", f"--job-name=yergey-{name}", f"--output={log_dir}/{name}-%A_%a.out", "--open-mode=append"]
    if array is not None:
        args.append(f"--array=0-{array - 1}")
    args += [f"--partition={a.partition}"] if a.partition else []
    args += [f"--account={a.account}"] if a.account else []
    if task:
        args += [f"--time={a.time}", f"--cpus-per-task={a.threads}", f"--mem={a.mem}", "--requeue",
                 f"--signal=B:USR1@{a.signal_lead}"]
    else:
        args += [f"--time={ANALYSIS_TIME}", "--cpus-per-task=1", f"--mem={a.mem}"]
    return args


def plan(a):
    """(slurm folder, {file name: text}, [(job name, sbatch args but the dependency, script, what it waits
    for: ("beds", task) for a bed task, a run array's name for the whole array)])."""
    root, folder = os.path.abspath(a.results), os.path.abspath(os.path.join(a.results, "slurm", a.study.name))
    table = a.study.table
    todo = pipeline.pending(a.study, root)
    beds = pipeline.beds_to_build(list(todo.values()), root)
    env = f"export STUDY_RESULTS={shlex.quote(root)}"
    jobs, files = [], {}
    if beds:
        files["beds.txt"] = "".join(shlex.join(pipeline.bed_command(b, root)) + "\n" for b in beds)
        body = [env, f"exec {TASK} {YADE_JOB} --threads={a.threads} -x $ARG"]
        jobs.append(("beds", sbatch_args(a, "beds", folder, array=len(beds)),
                     batch_script(body, os.path.join(folder, "beds.txt")), []))
    for bed in sorted({pipeline.bed_of(r) for r in todo.values()}):
        lines = [n for n, r in todo.items() if pipeline.bed_of(r) == bed]
        name = f"runs-{bed[0]}-" + os.path.basename(paths.bed_folder(root, *bed))
        files[f"{name}.txt"] = "".join(f"{table}:{n}\n" for n in lines)
        body = [env, f"exec {TASK} {YADE_JOB} --threads={a.threads} -x {REPO}/yade_scripts/flow_run.py $ARG"]
        after = [("beds", beds.index(bed))] if bed in beds else []
        jobs.append((name, sbatch_args(a, name, folder, array=len(lines)),
                     batch_script(body, os.path.join(folder, f"{name}.txt")), after))
    named = a.study.name if a.study.generated else a.study.table     # a table file of one's own: by its path
    study_args = f"{shlex.quote(named)} --results {shlex.quote(root)}"
    body = ["status=0", f"/usr/bin/python3 -m studies check {study_args} || status=1",
            f"/usr/bin/python3 -m studies report {study_args} || status=1", 'exit "$status"']
    jobs.append(("analysis", sbatch_args(a, "analysis", folder, task=False), batch_script(body),
                 [j[0] for j in jobs if j[0].startswith("runs-")]))
    return folder, files, jobs


def dependency(after, job_id):
    """sbatch's --dependency: afterok on a bed's own task, afterany on whole run arrays."""
    parts = [f"afterok:{job_id(j[0])}_{j[1]}" if isinstance(j, tuple) else f"afterany:{job_id(j)}" for j in after]
    return ",".join(parts)


def submit(a):
    folder, files, jobs = plan(a)
    ids = {}
    job_id = lambda name: ids.get(name, f"<{name}>")        # noqa: E731  (placeholders in a dry run)
    if not a.dry_run:
        os.makedirs(folder, exist_ok=True)
        for name, text in files.items():
            results.atomic_write(os.path.join(folder, name), text)
    for name, args, script, after in jobs:
        if after:
            args = args + [f"--dependency={dependency(after, job_id)}", "--kill-on-invalid-dep=yes"]
        path = os.path.join(folder, f"{name}.sh")
        if a.dry_run:
            print(f"$ sbatch {shlex.join(args)} {path}\n" + "".join(f"    {line}\n" for line in script.splitlines()))
            if f"{name}.txt" in files:
                tasks = files[f"{name}.txt"].splitlines()
                print(f"    # {len(tasks)} tasks: " + "; ".join(tasks[:3]) + (" ..." if len(tasks) > 3 else "") + "\n")
            continue
        results.atomic_write(path, script)
        if name == "analysis" and a.wait:
            return wait_for(args, path, ids, folder)
        ids[name] = sbatch(args, path)
        print(f"submitted {name}: job {ids[name]}", flush=True)
    if not a.dry_run:
        follow(ids, folder)
    return 0


def sbatch(args, path):
    out = subprocess.run(["sbatch"] + args + [path], capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError(f"sbatch: {out.stderr.strip() or out.stdout.strip()}")
    return out.stdout.strip().split(";")[0]


def follow(ids, folder):
    results.write_json(os.path.join(folder, "jobs.json"), ids)
    print(f"follow with: squeue -j {','.join(ids.values())}   (logs: {folder}/*.out; job ids in {folder}/jobs.json)")


def wait_for(args, path, ids, folder):
    """Submit the last job with sbatch --wait: its id is printed at once, its exit status returned."""
    proc = subprocess.Popen(["sbatch", "--wait"] + args + [path], stdout=subprocess.PIPE, text=True)
    ids["analysis"] = proc.stdout.readline().strip().split(";")[0]
    print(f"submitted analysis: job {ids['analysis']}", flush=True)
    follow(ids, folder)
    print("waiting for the analysis job ...", flush=True)
    proc.stdout.read()
    return proc.wait()


def main(study, a):
    """Submit ``study`` with the parsed options ``a`` (add_options' and --results); exit status 2 on bad input."""
    try:
        a = resolve(study, a)
        pipeline.validate(study)
        return submit(a)
    except (ValueError, OSError, RuntimeError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2

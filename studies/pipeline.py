"""Running a study here: check its table, restore the reference, build its beds, run its table with
yade-batch, check the runs, write its report (studies/__main__.py's ``run`` and its steps).

Nothing here imports YADE: beds are built and runs made by yade_scripts/build_bed.py and
yade_scripts/flow_run.py in processes of their own (under /usr/bin/python3, tools/yade-job).
"""
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

from analysis import style
from engines.contacts import Contacts
from store import archive, declare, params, paths, results, setups, tables
from store.paths import bed_folder, run_folder

PYTHON = "/usr/bin/python3"


def validate(study):
    """Every run of the study checked (store/params.py): ValueError names the first bad field; and its
    table on disk is the one its declaration generates (a study run for the first time gets it written)."""
    for r in study.runs:
        params.check(dict(r.params))
    if study.generated and study.runs and not os.path.exists(study.table):
        results.atomic_write(study.table, study.table_text())
        print(f"table: {os.path.relpath(study.table, paths.REPO)} written from studies/{study.name}.py", flush=True)
    if study.generated and study.runs and open(study.table).read() != study.table_text():
        raise ValueError(f"table: {os.path.relpath(study.table, paths.REPO)} is not the table studies/{study.name}.py "
                         f"declares; write it with /usr/bin/python3 -m studies tables")


def bed_of(row):
    """(bed set, case, seed, u_star, contacts, d_mm, nu_mm2_s) of the bed a table row runs on."""
    return (row["preset"], row.get("case", 5), row.get("seed", 1), row.get("u_star", 0.0), Contacts.of(row),
            row.get("d_mm", 0.0), row.get("nu_mm2_s", 0.0))


def base_of(bed):
    """The bed with the default contacts that a bed of other contacts is derived from."""
    return bed[:4] + (Contacts(),) + bed[5:]


def run_status(root, bedset, description):
    path = os.path.join(run_folder(root, bedset, description), "meta.json")
    return results.read_json(path).get("status", "unknown") if os.path.exists(path) else "missing"


def pending(study, root="results"):
    """{table line: row} of the study's runs not complete."""
    return {n: r for n, r in tables.read_lines(study.table).items()
            if run_status(root, r["preset"], r["description"]) != "complete"}


def beds_to_build(rows, root="results"):
    """The beds ``rows`` need that have no saved state yet (scene or compact), sorted."""
    return sorted(b for b in {bed_of(r) for r in rows} if paths.bed_state(bed_folder(root, *b)) is None)


def bed_command(bed, root="results"):
    """The build_bed.py command line of a bed (also what a SLURM bed task runs); a bed of other
    contacts is derived from its base bed, which the same command builds first if missing."""
    contacts = bed[4]
    variant = ["--from", bed_folder(root, *base_of(bed))] + params.contact_options(contacts)
    return [os.path.join(paths.TABLES, "build_bed.py"), "--preset", bed[0], "--case", str(bed[1]), "--seed", str(bed[2]),
            "--out", bed_folder(root, *bed), "--extra-t-plus", f"{setups.bedset(bed[0]).method.extra_settle_t_plus:g}"] + (
            ["--u-star", repr(bed[3])] if bed[3] else []) + (["--d-mm", repr(bed[5])] if bed[5] else []) + (
            ["--nu-mm2-s", repr(bed[6])] if bed[6] else []) + (
            variant if contacts != Contacts() else [])


def build_beds(study, jobs, root="results"):
    """Build every bed the study's runs not yet complete need, ``jobs`` at a time; 1 if one failed."""
    rows = list(pending(study, root).values())
    todo = beds_to_build(rows, root)
    needed = len({bed_of(r) for r in rows})
    print(f"beds: {needed} needed, {needed - len(todo)} already built, {len(todo)} to build", flush=True)

    def build(bed):
        folder = bed_folder(root, *bed)
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, "build.log"), "a") as log:
            code = subprocess.call([PYTHON] + bed_command(bed, root), stdout=log, stderr=subprocess.STDOUT,
                                   env=paths.script_env())
        print(f"bed {os.path.relpath(folder, root)}: {'built' if code == 0 else 'FAILED'} (log {folder}/build.log)",
              flush=True)
        return code

    with ThreadPoolExecutor(max(1, jobs)) as pool:
        codes = list(pool.map(build, todo))
    return 1 if any(codes) else 0


def run_table(study, jobs, root="results"):
    """yade-batch on the study's table, ``jobs`` at a time, one thread each, without YADE's servers
    (tools/yade-batch-local, tools/yade-job); a complete run skips itself. yade-batch exits 0 whatever
    its jobs did: check() says."""
    logs = os.path.join(root, "logs", study.name)
    os.makedirs(logs, exist_ok=True)                 # yade-batch hangs if the log folder is missing
    env = paths.script_env(STUDY_RESULTS=root)      # read by yade_scripts/flow_run.py
    return subprocess.call([os.path.join(paths.TOOLS, "yade-batch-local"), "--job-threads=1", "-j", str(jobs),
                            "--executable", os.path.join(paths.TOOLS, "yade-job"), "--log", os.path.join(logs, "@.log"),
                            study.table, os.path.join(paths.TABLES, "flow_run.py")], env=env)


def check(study, root="results"):
    """Each run's status from its meta.json; 1 if any is missing, failed or incomplete."""
    bad = []
    for r in study.runs:
        status = run_status(root, r.bedset, r.description)
        if status != "complete":
            bad.append(r.description)
        print(f"  {r.description:28s} {status}")
    print(f"runs: {len(study.runs) - len(bad)} of {len(study.runs)} complete" +
          (f"; not complete: {', '.join(bad)}" if bad else ""))
    return 1 if bad else 0


def restore(root="results"):
    """Copy the committed reference results into ``root`` where it lacks them (store/archive.py)."""
    for name in sorted(setups.BEDSETS):
        if os.path.isdir(os.path.join(paths.REFERENCE, name)):
            copied = archive.restore(root, name)
            if copied:
                print(f"reference: {len(copied)} runs and beds of {name} restored into {root}/{name}", flush=True)
    return 0


def report(study, root="results", docs=False, into=None):
    """The study's report of the results under ``root`` into <into>/reports/<name>/ (report.md and its figures;
    ``into`` is ``root`` by default, results/ for the committed reference/, which holds data only); with
    ``docs``, its blocks also into its page and its figures into docs/figures/ (from the reference results:
    tests/test_docs.py checks them)."""
    if study.report is None:
        return 0
    same = os.path.abspath(root) == os.path.abspath(paths.REFERENCE)
    out = paths.report_folder(into or (os.path.join(paths.REPO, "results") if same else root), study.name)
    os.makedirs(out, exist_ok=True)
    blocks = study.report(root, out)
    text = "\n\n".join([f"# {study.name}: {study.about}"] + [f"## {name}\n\n{md.strip()}" for name, md in blocks.items()])
    results.atomic_write(os.path.join(out, "report.md"), text + "\n")
    if docs:
        page = open(study.page).read() if os.path.exists(study.page) else declare.new_page(study.name, study.about, blocks)
        results.atomic_write(study.page, declare.fill(page, study.name, blocks))
        for name, fig in (study.figures(root) if study.figures else {}).items():
            style.save_png(fig, os.path.join(paths.DOC_FIGURES, f"{name}.png"))
    print(f"report: {study.name} -> {out}/report.md" + (f" and {os.path.relpath(study.page, paths.REPO)}" if docs else ""),
          flush=True)
    return 0


def run(study, jobs=2, root="results", from_reference=False, figures_only=False):
    """The whole study: validate, restore (with ``from_reference``), beds, runs, check, report; the exit status
    is 1 if a bed or run failed, the report written all the same. With ``figures_only`` nothing is run or
    copied: the report reads reference/ where it lies and is written under ``root``."""
    validate(study)
    if figures_only:
        report(study, paths.REFERENCE, into=root)
        print(f"results: {root} (reports/{study.name}/ for the report and figures, from reference/)")
        return 0
    if from_reference:
        restore(root)
    status = 0
    if study.runs:
        status |= build_beds(study, jobs, root)
        run_table(study, jobs, root)
        status |= check(study, root)
    report(study, root)
    print(f"results: {root} (reports/{study.name}/ for the report and figures)", file=sys.stderr if status else sys.stdout)
    return status

"""Copies what a study commits (docs/results/<study>/) out of its output folder: the report
and its plots, and per case, bin and targeted-experiment variant the small files that say
what ran and what it gave (summaries, forces CSV, plots, wall times, the bins' info and
packing, the variants' soil fragments). Never the restart files, the VTK dumps or the logs:
the first two are hundreds of megabytes and rebuilt by rerunning, the logs are kept in OUT.
The report's links are relative to its folder, so the copy keeps OUT's layout."""
import filecmp
import glob
import os
import re
import shutil

from ..io.paths import ROOT

# per kind of folder, the files that are published (glob patterns)
CASE_FILES = ("summary.json", "forces.csv", "*.png", "wall_s.txt", "segments.csv", "pull_start.liggghts",
              "bin.txt")
# a targeted experiment's case: the same without its ParaView picture (a third of a megabyte
# each, twenty-odd cases; the report shows the study's cases' pictures, not the experiments')
EXPERIMENT_CASE_FILES = tuple(p for p in CASE_FILES if p != "*.png") + ("forces.png", "loosening.png")
BIN_FILES = ("soilbin_info.liggghts", "packing.txt", "build_wall_s.txt", "fragment.sha256")
STUDY_FILES = ("report.md", "*.png")


def copy_matching(src_dir, dest_dir, patterns):
    """Copies SRC_DIR's files that match any of the glob PATTERNS into DEST_DIR (made only when
    there is something to copy); the number copied."""
    n = 0
    for pattern in patterns:
        for path in glob.glob(os.path.join(src_dir, pattern)):
            os.makedirs(dest_dir, exist_ok=True)
            shutil.copy2(path, os.path.join(dest_dir, os.path.basename(path)))
            n += 1
    return n


def publish_bin_record(case_dir):
    """A case's bin.txt names the bin the pull started from by its path on the machine that ran
    it (/work/..., the runner's OUT); published, it names it by the folder the bin is published
    in beside the case, bins/<name> from the study's (or variant's) folder: the path holds no
    machine's layout, and the runner and the restore compare only the folder's name."""
    record = os.path.join(case_dir, "bin.txt")
    if not os.path.exists(record):
        return
    name = os.path.basename(os.path.normpath(open(record, encoding="utf-8").read().strip()))
    with open(record, "w", encoding="utf-8") as f:
        f.write(f"bins/{name}\n")


def publish_bin(src_dir, dest_dir):
    """Copies a bin's BIN_FILES from SRC_DIR to DEST_DIR; the number copied. A bin is published
    once built (its build_wall_s.txt is written after LIGGGHTS returns): a bin still building
    holds only its fragment.sha256 and is left out. A bin built again into the same packing
    (packing.txt the same to the byte: a new machine's study rebuilds its bins) keeps the
    build time already published, the first build's: a rebuild's, often beside other work,
    measures the machine's load more than the bin, and stays in SRC_DIR's record."""
    if not os.path.exists(os.path.join(src_dir, "build_wall_s.txt")):
        return 0
    same = [os.path.join(d, "packing.txt") for d in (src_dir, dest_dir)]
    keep = (os.path.exists(os.path.join(dest_dir, "build_wall_s.txt")) and all(map(os.path.exists, same))
            and filecmp.cmp(*same, shallow=False))
    n = copy_matching(src_dir, dest_dir, [p for p in BIN_FILES if not (keep and p == "build_wall_s.txt")])
    # the bin's info and stamp name the soil fragment by its path on the machine that built the
    # bin; published, by its path in the repository (the restore compares the hash, not the path)
    for name in ("soilbin_info.liggghts", "fragment.sha256"):
        path = os.path.join(dest_dir, name)
        if os.path.exists(path):
            text = open(path, encoding="utf-8").read()
            with open(path, "w", encoding="utf-8") as f:
                f.write(text.replace(ROOT + os.sep, ""))
    return n


def publish(out, dest):
    """Copies OUT's report, plots, cases and bins (and OUT/experiments/<variant>/'s) to DEST;
    returns the number of files. A link of the report that does not resolve in DEST is an
    error that names it."""
    if not os.path.exists(os.path.join(out, "report.md")):
        raise SystemExit(f"publish: {out}/report.md missing: write the report first (tillage_runner.py without --no-report)")
    n = copy_matching(out, dest, STUDY_FILES)
    roots = [("", out)] + [(os.path.join("experiments", os.path.basename(v)), v)
                           for v in sorted(glob.glob(os.path.join(out, "experiments", "*"))) if os.path.isdir(v)]
    for rel, root in roots:
        for case in sorted(glob.glob(os.path.join(root, "cases", "*"))):
            if os.path.exists(os.path.join(case, "done")):
                published_case = os.path.join(dest, rel, "cases", os.path.basename(case))
                n += copy_matching(case, published_case, EXPERIMENT_CASE_FILES if rel else CASE_FILES)
                publish_bin_record(published_case)
        for b in sorted(glob.glob(os.path.join(root, "bins", "*"))):
            n += publish_bin(b, os.path.join(dest, rel, "bins", os.path.basename(b)))
        n += copy_matching(os.path.join(root, "soils"), os.path.join(dest, rel, "soils"), ("*.liggghts",))
        if rel:  # a variant's own figures (the baseline's in the paper's form)
            n += copy_matching(root, os.path.join(dest, rel), ("*.png",))
    text = open(os.path.join(dest, "report.md"), encoding="utf-8").read()
    broken = [link for link in re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text)
              if not os.path.exists(os.path.join(dest, link))]
    if broken:
        raise SystemExit(f"publish: {dest}/report.md links to {', '.join(broken)}, not in {out}")
    return n

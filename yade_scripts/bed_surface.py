"""The column tops (surface.csv) of beds built before build_bed.py wrote them.

    /usr/bin/python3 -m yade_scripts.bed_surface BED_FOLDER [BED_FOLDER ...]

Loads each settled bed's scene and writes, beside its bed.json, the highest sphere top of
every d-wide column (yade_scripts/scene.py write_column_tops), which analysis/surface.py
reads. A folder that already has surface.csv, or holds no settled bed, is left alone.
"""
import os
import sys

from yade_scripts import scene  # noqa: E402  (imports YADE)
from store import results  # noqa: E402
from yade import O  # noqa: E402


def main(folders):
    status = 0
    for folder in folders:
        record, path = os.path.join(folder, "bed.json"), os.path.join(folder, "bed.yade.gz")
        target = os.path.join(folder, "surface.csv")
        if os.path.exists(target):
            print(f"{folder}: surface.csv exists; left alone", flush=True)
            continue
        if not (os.path.exists(record) and os.path.exists(path)) or results.read_json(record).get("status", "settled") != "settled":
            print(f"error: bed: {folder} holds no settled bed (bed.json and bed.yade.gz)", file=sys.stderr)
            status = 2
            continue
        O.load(path)
        cell = results.read_json(record)["cell_m"]
        scene.write_column_tops(target, cell[0], cell[1])
        print(f"{folder}: surface.csv written", flush=True)
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

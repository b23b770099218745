#!/usr/bin/python3
"""Layer size study (issue P7): the sheared layer at ~500 to ~4000 disks
(size_consolidate.yaml, then size_shear.yaml), analysed with
validation/lib/study.py against the largest layer (8000 disks). The scatter between the
two independently consolidated 2000-disk packings is the packing noise
floor (two seeds at 500 and 1000 disks show how it grows as N falls).

Writes validation/accuracy/size.json, size_table.md, size_work_precision.png.

  /usr/bin/python3 validation/accuracy/analyze_size.py [out/accuracy_size/shear]
"""
import json
import os
import sys

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "validation", "lib"))
import study  # noqa: E402

CASES = ["N8000_s1", "N4000_s1", "N2000_s1", "N2000_s2", "N1000_s1", "N1000_s2", "N500_s1", "N500_s2"]
MEANS, CHANGES = ["friction", "sliding_fraction"], ["volume_strain"]


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "out", "accuracy_size", "shear")
    result = study.analyze(out, {"layer_size": CASES}, ["N2000_s1", "N2000_s2"], ("shear_strain", 0.1, 0.3),
                           MEANS, CHANGES)
    F = result["families"]["layer_size"]
    for r in F["rows"]:
        with h5py.File(os.path.join(out, r["case"] + ".h5"), "r") as f:
            r["particles"] = int(f["derived"].attrs["particles"])
            r["period_x_mm"] = 1e3 * float(f["parameters/scene/domain"].attrs["period_x"])
            r["thickness_mm"] = 1e3 * float(f["series"]["layer_thickness"][0])
    result["command"] = ("build/bin/gouge sweep validation/accuracy/size_consolidate.yaml -j 2 && "
                         "build/bin/gouge sweep validation/accuracy/size_shear.yaml -j 2 && "
                         "/usr/bin/python3 validation/accuracy/analyze_size.py")
    with open(os.path.join(HERE, "size.json"), "w") as f:
        json.dump(result, f, indent=1)
    lines = ["| case | particles | period × thickness (mm) | wall s | mu_f | err | sliding | err | dilatancy 10-30 % | err |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in F["rows"]:
        lines.append(f"| {r['case']} | {r['particles']} | {r['period_x_mm']:.0f} × {r['thickness_mm']:.1f} | {r['wall_s']:.0f} | "
                     f"{r['friction']:.3f} | {r['friction_error']:.3f} | {r['sliding_fraction']:.3f} | "
                     f"{r['sliding_fraction_error']:.3f} | {r['volume_strain']:.4f} | {r['volume_strain_error']:.4f} |")
    noise = result["realization_scatter_std"]
    lines += ["", "Packing scatter, std over N2000_s1 and N2000_s2: " + ", ".join(f"{k} {v:.4f}" for k, v in noise.items())]
    with open(os.path.join(HERE, "size_table.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    study.plot(result, MEANS + CHANGES, os.path.join(HERE, "size_work_precision.png"),
               "layer size: error against the 8000-disk layer (10-30 % strain) against run time")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Puts the nine-packing Figure 7 (steps_nine/summary.json, run.sh
--extended) into the main summary.json: every fig7_* key and the fixed-mass
rate dependence from the steps (fig4_dmu_dlnv_healing,
fig4_dmu_dlnv_fixed_density_control, with _se), replacing the three-packing
values, which stay under fig7_three_packings. fig7_packings says which.

  /usr/bin/python3 validation/morgan2002/merge_fig7_nine.py
"""
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))
FIXED_MASS = ("fig4_dmu_dlnv_healing", "fig4_dmu_dlnv_fixed_density_control")


def moved(key):
    return key.startswith("fig7_") or any(key.startswith(k) for k in FIXED_MASS)


def main():
    main_path = os.path.join(HERE, "summary.json")
    nine_path = os.path.join(HERE, "steps_nine", "summary.json")
    summary, nine = json.load(open(main_path)), json.load(open(nine_path))
    three = {k: v for k, v in summary.items() if moved(k) and k not in ("fig7_packings", "fig7_three_packings")}
    for k in three:
        del summary[k]
    summary.update({k: v for k, v in nine.items() if moved(k)})
    summary["fig7_three_packings"] = three
    summary["fig7_packings"] = nine["fig7_table"]["fixed_density_b0.01_down"]["branches"]
    summary.setdefault("runtime_s", {})["fig7"] = nine.get("runtime_s", {}).get("fig7")
    with open(main_path, "w") as f:
        json.dump(summary, f, indent=1, sort_keys=True)
    print(f"summary.json: Figure 7 keys from {summary['fig7_packings']} packings")


if __name__ == "__main__":
    main()

"""The hostile-input corpus: one Case per input that must be refused (or,
where stated, accepted), with the exit code and a fragment of the message
it must produce. run_corpus.py runs them; see its docstring for the checks.

Every sandbox starts with BASE_FILES and three earlier runs
(TEMPLATE_RUNS): base.yaml finished (prior.h5, prior.ckpt.h5), base.yaml
stopped at 0.02 s (mid.h5, mid.ckpt.h5, resumable with base.yaml), and
csv.yaml stopped at 0.02 s (midcsv.h5, .ckpt.h5, .csv). Exit codes: 0 done,
1 run failed, 2 bad input.
"""
from dataclasses import dataclass, field
import os

DIRECTORY = object()  # a file entry that makes a directory


@dataclass
class Symlink:
    target: str


BASE = """title: hostile-corpus base
plugins: [integrator, body_force, basic_measurements]
time:
  dt: 1 ms
particles:
  - type: inline
    group: gouge
    density: 2650 kg/m^3
    unit: mm
    xyr: [[0, 0, 1], [3, 0, 0.5], [6, 0, 2]]
engines:
  - type: force_resetter
  - type: body_force
    acceleration: [0 m/s^2, -9.81 m/s^2]
  - type: newton
    damping: 0.1
run:
  time: 0.05 s
output:
  file: prior.h5
  every: 10
  checkpoint: prior.ckpt.h5
  measure:
    - type: kinetic_energy
"""

# A scene reading its disks from a text packing (pack.txt).
PACKED = BASE.replace("plugins: [integrator, body_force, basic_measurements]",
                      "plugins: [integrator, body_force, basic_measurements, packing]").replace(
    """  - type: inline
    group: gouge
    density: 2650 kg/m^3
    unit: mm
    xyr: [[0, 0, 1], [3, 0, 0.5], [6, 0, 2]]""",
    """  - type: text_file
    file: pack.txt
    density: 2650 kg/m^3""")
PACKING = "# x y r [m] group\n0 0 0.001 gouge\n0.003 0 0.0005 gouge\n0.006 0 0.002 gouge\n"

# The base scene with a CSV copy of the series (a writer with its own file).
WITH_CSV = BASE.replace("plugins: [integrator, body_force, basic_measurements]",
                        "plugins: [integrator, body_force, basic_measurements, csv_writer]") + \
    "  writers:\n    - type: csv_series\n"

BASE_FILES = {"base.yaml": BASE, "packed.yaml": PACKED, "pack.txt": PACKING, "csv.yaml": WITH_CSV}
# The template's runs (run_corpus.prepare_prior), each with the file it must
# leave: base.yaml -> prior.*; base.yaml to 0.02 s -> mid.*; csv.yaml to
# 0.02 s -> midcsv.* (with midcsv.csv).
MID_RUN = ["run", "base.yaml", "-q", "--set", "run.time=0.02 s", "--set", "output.checkpoint=mid.ckpt.h5",
           "-o", "mid.h5"]
TEMPLATE_RUNS = [(["run", "base.yaml", "-q"], "prior.ckpt.h5"), (MID_RUN, "mid.ckpt.h5"),
                 (["run", "csv.yaml", "-q", "--set", "run.time=0.02 s", "--set", "output.checkpoint=midcsv.ckpt.h5",
                   "-o", "midcsv.h5"], "midcsv.csv")]


@dataclass
class Case:
    name: str
    args: list
    exit: int = 2
    message: str = ""
    files: dict = field(default_factory=dict)
    setup: object = None      # setup(sandbox_dir): e.g. corrupt a checkpoint with h5py
    changes: tuple = ()       # sandbox files this case may change
    timeout: float = 30


def scene(old, new, text=BASE):
    """The base scene with one piece of text replaced (it must be there)."""
    assert old in text, old
    return text.replace(old, new, 1)


def run(name, text, message, exit=2, extra=(), **kw):
    """A case: `gouge run s.yaml` on the scene text given."""
    return Case(name, ["run", "s.yaml", "-q", *extra], exit, message, files={"s.yaml": text, **kw.pop("files", {})},
                **kw)


def packing(name, text, message, exit=2):
    return Case(name, ["run", "s.yaml", "-q"], exit, message, files={"s.yaml": PACKED.replace("pack.txt", "p.txt"),
                                                                    "p.txt": text})


def corrupt_checkpoint(edit):
    """setup(): copy mid.ckpt.h5 to bad.ckpt.h5 and apply edit(h5py.File)."""
    def setup(box):
        import shutil
        import h5py
        shutil.copy(os.path.join(box, "mid.ckpt.h5"), os.path.join(box, "bad.ckpt.h5"))
        with h5py.File(os.path.join(box, "bad.ckpt.h5"), "r+") as f:
            edit(f)
    return setup


def set_value(path, index, value):
    def edit(f):
        d = f[path][...]
        d[index] = value
        f[path][...] = d
    return edit


def set_attr(name, value):
    def edit(f):
        f.attrs[name] = value
    return edit


def delete(path):
    def edit(f):
        del f[path]
    return edit


def resume(name, edit, message):
    return Case(name, ["run", "base.yaml", "-q", "--resume", "bad.ckpt.h5", "-o", "mid.h5"], 2, message,
                setup=corrupt_checkpoint(edit))


# A writer's file (CSV, packing text) is an output like the others: name,
# scene, the writers, the message.
WRITER_CLASHES = [
    ("writer_file_is_the_scene", "csv.yaml", "[{type: csv_series, file: csv.yaml}]",
     "output.writers.0 (csv_series) 'csv.yaml' is a scene file"),
    ("writer_file_is_the_output", "csv.yaml", "[{type: csv_series, file: new.h5}]",
     "output.file and output.writers.0 (csv_series) are the same file"),
    ("writer_file_is_the_packing", "packed.yaml", "[{type: packing_text, file: pack.txt}]",
     "output.writers.0 (packing_text) 'pack.txt' is the text_file particle source's file"),
    ("writer_file_is_the_checkpoint", "csv.yaml", "[{type: csv_series, file: prior.ckpt.h5}]",
     "output.checkpoint and output.writers.0 (csv_series) are the same file"),
    ("writer_dir_unmakeable", "csv.yaml", "[{type: csv_series, file: afile/x.csv}]",
     "cannot create the directory of output.writers.0 (csv_series) 'afile/x.csv'"),
    ("two_writers_one_file", "csv.yaml", "[{type: csv_series, file: a.csv}, {type: csv_series, file: a.csv}]",
     "output.writers.0 (csv_series) and output.writers.1 (csv_series) are the same file"),
]

CASES = [
    # --- the scene file: YAML itself -------------------------------------
    run("scene_empty", "", "the scene file is empty"),
    run("scene_only_comments", "# nothing here\n", "the scene file is empty"),
    run("scene_unclosed_bracket", scene("xyr: [[0, 0, 1]", "xyr: [[0, 0, 1"), "s.yaml:"),
    run("scene_tab_indent", scene("  dt: 1 ms", "\tdt: 1 ms"), "s.yaml:"),
    run("scene_top_level_list", "- a\n- b\n", "map"),
    run("scene_top_level_scalar", "hello\n", "map"),
    run("scene_duplicate_key", scene("  dt: 1 ms", "  dt: 1 ms\n  dt: 2 ms"), "dt"),
    run("scene_binary_garbage", "\x00\x01\x02\xff\xfe garbage \x00", "s.yaml"),
    run("scene_alias_bomb",
        "a: &a [x, x, x, x, x, x, x, x, x, x]\n" + "".join(
            f"{chr(98 + i)}: &{chr(98 + i)} [" + ", ".join([f"*{chr(97 + i)}"] * 10) + "]\n" for i in range(8)),
        "alias"),
    run("scene_deep_nesting", "title: " + "[" * 5000 + "]" * 5000 + "\n", "s.yaml"),
    # yaml-cpp takes at most 1024 characters as a plain key (the YAML limit).
    run("scene_long_key", scene("title: hostile-corpus base", "t" * 100000 + ": 1"), "s.yaml:1:100001: YAML syntax error"),
    run("scene_long_value", scene("title: hostile-corpus base", "title: " + "t" * 1000000), "", exit=0,
        extra=("-o", "long.h5", "--set", "output.checkpoint=long.ckpt.h5")),
    Case("scene_utf8_bom", ["run", "s.yaml", "-q", "-o", "bom.h5", "--set", "output.checkpoint=bom.ckpt.h5"], 0, "",
         files={"s.yaml": "\ufeff" + BASE}),
    Case("scene_crlf_line_ends", ["run", "s.yaml", "-q", "-o", "crlf.h5", "--set", "output.checkpoint=crlf.ckpt.h5"], 0, "",
         files={"s.yaml": BASE.replace("\n", "\r\n")}),
    # --- the scene file: keys and values ---------------------------------
    run("key_misspelled", scene("  dt: 1 ms", "  dtt: 1 ms"), "s.yaml:4"),
    run("key_unknown_top_level", BASE + "outptu: {}\n", "outptu"),
    run("engine_type_unknown", scene("type: newton", "type: newtn"), "newtn"),
    run("engine_type_missing", scene("  - type: newton\n    damping: 0.1", "  - damping: 0.1"), "type"),
    run("plugin_unknown", scene("basic_measurements]", "basic_measurements, no_such_plugin]"), "no_such_plugin"),
    run("plugin_path_traversal", scene("basic_measurements]", "basic_measurements, ../../../etc/passwd]"), "plugin"),
    run("engines_not_a_list", scene("engines:\n  - type: force_resetter", "engines: 7\nx:\n  - type: force_resetter"),
        "engines"),
    run("engine_order_integrator_first",
        scene("  - type: force_resetter\n  - type: body_force\n    acceleration: [0 m/s^2, -9.81 m/s^2]\n"
              "  - type: newton\n    damping: 0.1",
              "  - type: newton\n    damping: 0.1\n  - type: force_resetter\n  - type: body_force\n"
              "    acceleration: [0 m/s^2, -9.81 m/s^2]"), "newton"),
    run("unit_missing", scene("dt: 1 ms", "dt: 1"), "unit"),
    run("unit_wrong_dimension", scene("dt: 1 ms", "dt: 1 kg"), "kg"),
    run("unit_unknown", scene("dt: 1 ms", "dt: 1 fortnights"), "fortnights"),
    run("dt_negative", scene("dt: 1 ms", "dt: -1 ms"), "dt"),
    run("dt_zero", scene("dt: 1 ms", "dt: 0 ms"), "dt"),
    run("dt_nan", scene("dt: 1 ms", "dt: nan ms"), "dt"),
    run("dt_inf", scene("dt: 1 ms", "dt: inf ms"), "dt"),
    run("dt_overflow", scene("dt: 1 ms", "dt: 1e999 ms"), "dt"),
    run("dt_trailing_junk", scene("dt: 1 ms", "dt: 1x ms"), "dt"),
    run("dt_safety_above_one", scene("dt: 1 ms", "dt_safety: 5"), "dt_safety"),
    run("density_negative", scene("density: 2650 kg/m^3", "density: -2650 kg/m^3"), "density"),
    run("density_string", scene("density: 2650 kg/m^3", "density: heavy"), "density"),
    run("damping_above_bound", scene("damping: 0.1", "damping: 1.5"), "damping"),
    run("integer_key_fractional", scene("every: 10", "every: 2.5"), "every"),
    run("integer_key_overflow", scene("every: 10", "every: 99999999999999999999999"), "every"),
    run("every_zero", scene("every: 10", "every: 0"), "every"),
    run("run_time_negative", scene("time: 0.05 s", "time: -1 s"), "time"),
    run("list_value_for_scalar", scene("damping: 0.1", "damping: [0.1, 0.2]"), "damping"),
    run("map_value_for_scalar", scene("damping: 0.1", "damping: {a: 1}"), "damping"),
    run("acceleration_wrong_length", scene("[0 m/s^2, -9.81 m/s^2]", "[0 m/s^2]"), "acceleration"),
    # --- inline particles -------------------------------------------------
    run("xyr_radius_zero", scene("[6, 0, 2]", "[6, 0, 0]"), "radius"),
    run("xyr_radius_negative", scene("[6, 0, 2]", "[6, 0, -2]"), "radius"),
    run("xyr_short_row", scene("[6, 0, 2]", "[6, 0]"), "xyr"),
    run("xyr_not_a_number", scene("[6, 0, 2]", "[6, zero, 2]"), "xyr"),
    run("xyr_nan", scene("[6, 0, 2]", "[.nan, 0, 2]"), "xyr"),
    run("particles_not_a_list", scene("particles:\n  - type: inline", "particles: 3\nxx:\n  - type: inline"),
        "particles"),
    run("particle_source_unknown", scene("type: inline", "type: hexagonal"), "hexagonal"),
    run("coincident_centres", scene("[3, 0, 0.5]", "[0, 0, 0.5]"), "particle 2 has the same centre (0, 0) m as its particle 1"),
    run("particle_behind_flat_wall", scene("time:\n  dt: 1 ms", "domain:\n  flat_walls: [{name: floor, point: [0 m, 0 m], "
        "normal: [0, 1]}]\ntime:\n  dt: 1 ms").replace("[3, 0, 0.5]", "[3, -1, 0.5]"),
        "particle 2 of generator 'inline'"),
    run("group_name_empty", scene("group: gouge", "group: ''"), "a group name must not be empty"),
    run("group_name_with_space", scene("group: gouge", "group: fault gouge"), "contains a space"),
    # --- includes ---------------------------------------------------------
    run("include_missing", "include: nowhere.yaml\n" + BASE, "nowhere.yaml"),
    run("include_cycle", "include: b.yaml\n" + BASE, "include cycle", files={"b.yaml": "include: s.yaml\n"}),
    run("include_directory", "include: adir\n" + BASE, "adir", files={"adir": DIRECTORY}),
    run("include_special_file", "include: /dev/zero\n" + BASE, "/dev/zero"),
    run("include_not_a_string", "include: {a: 1}\n" + BASE, "include"),
    # --- packings ---------------------------------------------------------
    Case("packing_missing_file", ["run", "s.yaml", "-q"], 2, "nofile.txt",
         files={"s.yaml": PACKED.replace("pack.txt", "nofile.txt")}),
    packing("packing_empty", "", "p.txt"),
    packing("packing_nul_in_number", "0 0 0.0\x0001 gouge\n0.003 0 0.0005 gouge\n", "p.txt:1"),
    packing("packing_trailing_junk", "0 0 0.001abc gouge\n", "p.txt:1"),
    packing("packing_short_line", "0 0 0.001 gouge\n0.003 0\n", "p.txt:2"),
    packing("packing_nan", "0 0 0.001 gouge\nnan 0 0.0005 gouge\n", "p.txt:2"),
    packing("packing_negative_radius", "0 0 -0.001 gouge\n", "p.txt:1"),
    packing("packing_coincident", "0 0 0.001 gouge\n0 0 0.0005 gouge\n", "same centre"),
    packing("packing_nul_in_x", "0.003\x005 0 0.001 gouge\n", "p.txt:1: column 1 ('0.003\\x005')"),
    packing("packing_binary", "\xff\xfe\x00\x01" * 64, "p.txt"),
    Case("packing_directory", ["run", "s.yaml", "-q"], 2, "pdir",
         files={"s.yaml": PACKED.replace("pack.txt", "pdir"), "pdir": DIRECTORY}),
    Case("packing_special_file", ["run", "s.yaml", "-q"], 2, "/dev/zero",
         files={"s.yaml": PACKED.replace("pack.txt", "/dev/zero")}),
    # --- the scene path ---------------------------------------------------
    Case("scene_missing", ["run", "nowhere.yaml"], 2, "nowhere.yaml"),
    Case("scene_is_directory", ["run", "adir"], 2, "adir", files={"adir": DIRECTORY}),
    Case("scene_is_special_file", ["run", "/dev/zero"], 2, "/dev/zero", timeout=10),
    Case("scene_is_fifo", ["run", "fifo.yaml"], 2, "fifo.yaml", timeout=10,
         setup=lambda box: os.mkfifo(os.path.join(box, "fifo.yaml"))),
    # --- the command line -------------------------------------------------
    Case("cli_no_command", [], 2, "usage"),
    Case("cli_unknown_command", ["frobnicate"], 2, "frobnicate"),
    Case("cli_unknown_option", ["run", "base.yaml", "--frobnicate"], 2, "--frobnicate"),
    Case("cli_set_without_equals", ["run", "base.yaml", "--set", "time.dt"], 2, "time.dt"),
    Case("cli_set_unknown_key", ["run", "base.yaml", "--set", "time.dtt=1 ms"], 2, "dtt"),
    Case("cli_set_bad_value", ["run", "base.yaml", "--set", "time.dt=fast"], 2, "dt"),
    Case("cli_set_bad_index", ["run", "base.yaml", "--set", "engines.9.damping=0.1"], 2, "engines"),
    Case("cli_threads_zero", ["run", "base.yaml", "--threads", "0"], 2, "threads"),
    Case("cli_threads_negative", ["run", "base.yaml", "--threads", "-2"], 2, "threads"),
    Case("cli_threads_text", ["run", "base.yaml", "--threads", "many"], 2, "threads"),
    Case("cli_output_empty", ["run", "base.yaml", "-o", ""], 2, "-o"),
    Case("cli_output_missing_value", ["run", "base.yaml", "-o"], 2, "-o"),
    Case("cli_resume_and_from", ["run", "base.yaml", "--resume", "mid.ckpt.h5", "--from", "mid.ckpt.h5"], 2,
         "--from"),
    Case("cli_describe_unknown", ["describe", "no_such_engine"], 2, "no_such_engine"),
    # --- output paths -----------------------------------------------------
    Case("output_is_the_scene", ["run", "base.yaml", "-o", "base.yaml"], 2, "base.yaml"),
    Case("output_is_the_packing", ["run", "packed.yaml", "-o", "pack.txt"], 2, "pack.txt"),
    Case("output_is_an_include", ["run", "s.yaml", "-o", "base.yaml"], 2, "base.yaml",
         files={"s.yaml": "include: base.yaml\n"}),
    Case("output_is_a_directory", ["run", "base.yaml", "-o", "adir"], 2, "adir", files={"adir": DIRECTORY}),
    Case("output_checkpoint_is_the_output", ["run", "base.yaml", "--set", "output.checkpoint=prior.h5"], 2,
         "prior.h5"),
    Case("output_in_missing_unmakeable_dir", ["run", "base.yaml", "-o", "afile/out.h5"], 2, "afile",
         files={"afile": "not a directory\n"}),
    Case("output_no_clobber", ["run", "base.yaml", "--no-clobber"], 2, "prior.h5"),
    Case("output_resume_is_the_output", ["run", "base.yaml", "--resume", "mid.ckpt.h5", "-o", "mid.ckpt.h5"], 2,
         "mid.ckpt.h5"),
    # --- checkpoints ------------------------------------------------------
    Case("resume_missing", ["run", "base.yaml", "--resume", "nowhere.ckpt.h5", "-o", "mid.h5"], 2,
         "nowhere.ckpt.h5"),
    Case("resume_not_hdf5", ["run", "base.yaml", "--resume", "text.ckpt.h5", "-o", "mid.h5"], 2, "text.ckpt.h5",
         files={"text.ckpt.h5": "this is not HDF5\n"}),
    Case("resume_truncated", ["run", "base.yaml", "--resume", "bad.ckpt.h5", "-o", "mid.h5"], 2, "bad.ckpt.h5",
         setup=lambda box: open(os.path.join(box, "bad.ckpt.h5"), "wb").write(
             open(os.path.join(box, "mid.ckpt.h5"), "rb").read()[:3000])),
    Case("resume_an_output_file", ["run", "base.yaml", "--resume", "prior.h5", "-o", "mid.h5"], 2, "prior.h5"),
    Case("resume_other_scene", ["run", "s.yaml", "--resume", "mid.ckpt.h5", "-o", "mid.h5"], 2, "mid.ckpt.h5",
         files={"s.yaml": scene("damping: 0.1", "damping: 0.2")}),
    resume("resume_uid_out_of_range", set_value("particles/uid", 1, 999999), "uid"),
    resume("resume_uid_duplicate", set_value("particles/uid", 1, 0), "uid"),
    resume("resume_position_nan", set_value("particles/x", 0, float("nan")), "x"),
    resume("resume_radius_negative", set_value("particles/radius", 2, -1.0), "radius"),
    resume("resume_group_out_of_range", set_value("particles/group", 0, 85), "group"),
    resume("resume_missing_column", delete("particles/vx"), "vx"),
    resume("resume_version_from_the_future", set_attr("checkpoint_version", 999), "version"),
    resume("resume_wrong_format", set_attr("format", "lammps-restart"), "format"),
    # A writer that refuses to resume (its CSV is gone) must leave the HDF5
    # output as it was: not truncated, not marked aborted.
    Case("resume_writer_file_missing", ["run", "csv.yaml", "-q", "--resume", "midcsv.ckpt.h5", "-o", "midcsv.h5"], 2,
         "midcsv.csv", setup=lambda box: os.remove(os.path.join(box, "midcsv.csv"))),
    # The second writer refuses the resume: the first one's CSV (with a row
    # past the checkpoint, as a kill leaves it) must not have been rewritten.
    Case("resume_second_writer_file_missing",
         ["run", "csv.yaml", "-q", "--resume", "midcsv.ckpt.h5", "-o", "midcsv.h5", "--set",
          "output.writers=[{type: csv_series}, {type: csv_series, file: more.csv}]"], 2, "more.csv",
         setup=lambda box: open(os.path.join(box, "midcsv.csv"), "a").write("0.03,30,0\n")),
    Case("from_missing", ["run", "base.yaml", "--from", "nowhere.ckpt.h5", "-o", "new.h5"], 2, "nowhere.ckpt.h5"),
    Case("from_changed_particles", ["run", "s.yaml", "--from", "mid.ckpt.h5", "-o", "new.h5"], 2, "particles",
         files={"s.yaml": scene("[6, 0, 2]", "[6, 0, 1.5]")}),
    # --- sweeps -----------------------------------------------------------
    Case("sweep_missing_scene", ["sweep", "sw.yaml", "--dry-run"], 2, "nowhere.yaml",
         files={"sw.yaml": "sweep: 1\nscene: nowhere.yaml\noutput_dir: sw\ncases:\n  - {name: a}\n"}),
    Case("sweep_duplicate_names", ["sweep", "sw.yaml", "--dry-run"], 2, "a",
         files={"sw.yaml": "sweep: 1\nscene: base.yaml\noutput_dir: sw\ncases:\n  - {name: a}\n  - {name: a}\n"}),
    Case("sweep_jobs_zero", ["sweep", "sw.yaml", "-j", "0"], 2, "-j",
         files={"sw.yaml": "sweep: 1\nscene: base.yaml\noutput_dir: sw\ncases:\n  - {name: a}\n"}),
    Case("sweep_case_name_path", ["sweep", "sw.yaml", "--dry-run"], 2, "name",
         files={"sw.yaml": "sweep: 1\nscene: base.yaml\noutput_dir: sw\ncases:\n  - {name: ../../escape}\n"}),
    Case("sweep_bad_set_key", ["sweep", "sw.yaml"], 2, "dtt",
         files={"sw.yaml": "sweep: 1\nscene: base.yaml\noutput_dir: sw\ncases:\n  - {name: a, set: {time.dtt: 1 ms}}\n"}),
] + [Case(name, ["run", scene, "-o", "new.h5", "--set", f"output.writers={writers}"], 2, message,
          files={"afile": "not a directory\n"})
     for name, scene, writers, message in WRITER_CLASHES]

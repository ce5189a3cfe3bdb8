#!/usr/bin/env python3
"""Writes the malformed scenario files of tests/data/malformed/ and EXPECTED.tsv (file, JSON path,
part of the reason) from one valid base scenario. Re-run after changing the cases; the files are
committed so the tests and the fuzz corpus do not depend on this script."""
import copy, json, pathlib

here = pathlib.Path(__file__).parent
base = {
  "name": "malformed_base", "mass": 58.0, "gravity": [0, 0, -9.81], "friction_sides": 8,
  "com_box": {"min": [-1, -1, 0.3], "max": [1, 1, 1.2]},
  "acceleration_polytope": {"vertices": [[0.5, 0, 0], [-0.5, 0, 0], [0, 0.5, 0], [0, -0.5, 0]]},
  "stances": [
    {"name": "s0", "action": "initial", "contacts": [
      {"name": "lfoot", "type": "surface", "position": [0, 0.1, 0], "normal": [0, 0, 1], "half_extents": [0.115, 0.07], "friction": 0.7},
      {"name": "rfoot", "type": "surface", "position": [0, -0.1, 0], "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "half_extents": [0.115, 0.07], "friction": 0.7}]},
    {"name": "s1", "action": "add", "contacts": [
      {"name": "lfoot", "type": "surface", "position": [0, 0.1, 0], "normal": [0, 0, 1], "half_extents": [0.115, 0.07], "friction": 0.7},
      {"name": "rfoot", "type": "surface", "position": [0, -0.1, 0], "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "half_extents": [0.115, 0.07], "friction": 0.7},
      {"name": "rhand", "type": "bilateral", "position": [0.3, -0.45, 1.1], "normal": [-0.6, 0, 0.8], "friction": 1.0, "fmin": 0, "fmax": 250}]},
    {"name": "s2", "action": "remove", "contacts": [
      {"name": "rfoot", "type": "surface", "position": [0, -0.1, 0], "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "half_extents": [0.115, 0.07], "friction": 0.7},
      {"name": "rhand", "type": "bilateral", "position": [0.3, -0.45, 1.1], "normal": [-0.6, 0, 0.8], "friction": 1.0, "fmin": 0, "fmax": 250}]}],
  "mpc": {"dt": 0.15, "horizon": 10, "lookahead": 2, "weights": {"state": 1, "jerk": 1e-4},
          "initial_state": {"c": [0, 0, 0.75]}, "target": [0.1, 0, 0.75]}}

cases = []
def case(name, path, reason, mutate=None, text=None):
    if text is None:
        doc = copy.deepcopy(base); mutate(doc); text = json.dumps(doc, indent=1)
    cases.append((name, path, reason, text))

def c(doc, s, k): return doc["stances"][s]["contacts"][k]
def all_contacts(doc, name, f):
    for st in doc["stances"]:
        for ct in st["contacts"]:
            if ct["name"] == name: f(ct)

case("not_json", "(document)", "not valid JSON at line 2, column 1", text='{"mass": 58,')
case("empty_file", "(document)", "not valid JSON", text="")
case("duplicate_key", "mass", 'duplicate key "mass"', text='{"mass": 58, "mass": 60}')
case("root_array", "(document)", "must be an object", text="[1, 2, 3]")
case("deep_nesting", "(document)", "nested more than 32", text="[" * 40 + "]" * 40)
case("mass_zero", "mass", "must be > 0", lambda d: d.update(mass=0))
case("mass_missing", "mass", "is required", lambda d: d.pop("mass"))
case("mass_string", "mass", "must be a number", lambda d: d.update(mass="58"))
case("mass_overflow", "mass", "must be a finite number", text=json.dumps(base).replace('"mass": 58.0', '"mass": 1e999'))
case("vertex_overflow", "acceleration_polytope.vertices[1][0]", "must be a finite number",
     text=json.dumps(base).replace("[-0.5, 0, 0]", "[-1e999, 0, 0]"))
case("friction_sides_two", "friction_sides", "must be >= 3", lambda d: d.update(friction_sides=2))
case("friction_sides_fraction", "friction_sides", "must be an integer", lambda d: d.update(friction_sides=8.5))
case("com_box_missing", "com_box", "is required", lambda d: d.pop("com_box"))
case("com_box_inverted", "com_box.max", "must be > com_box.min componentwise (z", lambda d: d["com_box"].update(max=[1, 1, 0.2]))
case("com_box_short", "com_box.min", "must have exactly 3 items", lambda d: d["com_box"].update(min=[-1, -1]))
case("unknown_top_field", "masss", "unknown field", lambda d: d.update(masss=1))
case("unknown_contact_field", "stances[0].contacts[0].frictoin", "unknown field", lambda d: c(d, 0, 0).update(frictoin=0.5))
case("stances_empty", "stances", "must not be empty", lambda d: d.update(stances=[]))
case("stance_no_contacts", "stances[0].contacts", "must not be empty", lambda d: d["stances"][0].update(contacts=[]))
case("duplicate_stance_name", "stances[2].name", 'duplicate stance name "s0" (also stances[0])', lambda d: d["stances"][2].update(name="s0"))
case("duplicate_contact_name", "stances[0].contacts[1].name", 'duplicate contact name "lfoot"',
     lambda d: c(d, 0, 1).update(name="lfoot"))
case("normal_zero", "stances[2].contacts[1].normal", "must be a non-zero 3-vector",
     lambda d: c(d, 2, 1).update(normal=[0, 0, 0]))
case("normal_and_rotation", "stances[0].contacts[0]", "either normal or rotation, not both",
     lambda d: c(d, 0, 0).update(rotation=[[1, 0, 0], [0, 1, 0], [0, 0, 1]]))
case("no_normal_no_rotation", "stances[0].contacts[0]", "needs a normal or a rotation", lambda d: c(d, 0, 0).pop("normal"))
case("rotation_not_orthonormal", "stances[0].contacts[1].rotation", "must be orthonormal within 1e-9",
     lambda d: c(d, 0, 1).update(rotation=[[1, 1e-6, 0], [0, 1, 0], [0, 0, 1]]))
case("rotation_reflection", "stances[0].contacts[1].rotation", "determinant +1",
     lambda d: c(d, 0, 1).update(rotation=[[1, 0, 0], [0, 1, 0], [0, 0, -1]]))
case("rotation_two_rows", "stances[0].contacts[1].rotation", "must have exactly 3 items",
     lambda d: c(d, 0, 1).update(rotation=[[1, 0, 0], [0, 1, 0]]))
case("surface_without_extents", "stances[0].contacts[0].half_extents", "is required for a surface contact",
     lambda d: c(d, 0, 0).pop("half_extents"))
case("half_extent_negative", "stances[0].contacts[0].half_extents[1]", "must be > 0",
     lambda d: c(d, 0, 0).update(half_extents=[0.1, -0.07]))
case("bilateral_with_extents", "stances[1].contacts[2].half_extents", "only allowed for a surface contact",
     lambda d: c(d, 1, 2).update(half_extents=[0.1, 0.1]))
case("friction_negative", "stances[0].contacts[0].friction", "must be >= 0", lambda d: c(d, 0, 0).update(friction=-0.1))
case("friction_missing", "stances[0].contacts[0].friction", "is required", lambda d: c(d, 0, 0).pop("friction"))
case("fmin_negative", "stances[1].contacts[2].fmin", "must be >= 0", lambda d: c(d, 1, 2).update(fmin=-1))
case("fmax_below_fmin", "stances[0].contacts[0].fmax", "must be > fmin", lambda d: c(d, 0, 0).update(fmin=50, fmax=20))
case("contact_type_unknown", "stances[0].contacts[0].type", "must be one of point, surface or bilateral",
     lambda d: c(d, 0, 0).update(type="plane"))
case("contact_name_empty", "stances[0].contacts[0].name", "must be a non-empty string", lambda d: c(d, 0, 0).update(name=""))
case("position_component_string", "stances[0].contacts[0].position[1]", "must be a number",
     lambda d: c(d, 0, 0).update(position=[0, "0.1", 0]))
case("action_unknown", "stances[1].action", "must be one of initial, add or remove", lambda d: d["stances"][1].update(action="append"))
case("first_not_initial", "stances[0].action", 'the first stance must be "initial"', lambda d: d["stances"][0].update(action="add"))
case("second_initial", "stances[1].action", 'only the first stance can be "initial"', lambda d: d["stances"][1].update(action="initial"))
case("add_two_contacts", "stances[2].contacts", 'an "add" stance must have exactly one contact more',
     lambda d: d["stances"][2].update(action="add"))
case("remove_moves_contact", "stances[2].contacts", 'contact "rfoot" differs from the one in stances[1]',
     lambda d: d["stances"][2]["contacts"][0].update(position=[0.05, -0.1, 0]))
case("vertices_empty", "acceleration_polytope.vertices", "must not be empty", lambda d: d["acceleration_polytope"].update(vertices=[]))
case("stance_polytope_short_vertex", "stances[1].acceleration_polytope.vertices[0]", "must have exactly 3 items",
     lambda d: d["stances"][1].update(acceleration_polytope={"vertices": [[0, 0]]}))
case("mpc_dt_zero", "mpc.dt", "must be > 0", lambda d: d["mpc"].update(dt=0))
case("mpc_horizon_zero", "mpc.horizon", "must be >= 1", lambda d: d["mpc"].update(horizon=0))
case("mpc_jerk_weight_zero", "mpc.weights.jerk", "must be > 0", lambda d: d["mpc"]["weights"].update(jerk=0))
case("mpc_initial_state_without_c", "mpc.initial_state.c", "is required", lambda d: d["mpc"].update(initial_state={"cd": [0, 0, 0]}))
case("gravity_null", "gravity", "must be an array", lambda d: d.update(gravity=None))

for old in here.glob("*.json"):
    old.unlink()
rows = ["# file\tpath\treason (a part of it)"]
for i, (name, path, reason, text) in enumerate(cases, 1):
    file = f"{i:02d}_{name}.json"
    (here / file).write_text(text + ("\n" if text else ""))
    rows.append(f"{file}\t{path}\t{reason}")
(here / "EXPECTED.tsv").write_text("\n".join(rows) + "\n")
print(len(cases), "malformed files")

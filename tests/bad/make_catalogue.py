#!/usr/bin/env python3
"""Writes the bad-input catalogue (tests/bad/<case>/), one folder per class of bad input: the files,
and case.json with the command to run ({dir}: the folder, {tmp}: a scratch directory), the exit
code and the words its one-line error must hold. The folders are committed; this script is how they
were made (run it from anywhere to rebuild them)."""
import json, os, shutil, struct, subprocess, sys, tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent

def box(lo, hi):
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    v = [(x0,y0,z0),(x1,y0,z0),(x1,y1,z0),(x0,y1,z0),(x0,y0,z1),(x1,y0,z1),(x1,y1,z1),(x0,y1,z1)]
    t = [(0,2,1),(0,3,2),(4,5,6),(4,6,7),(0,1,5),(0,5,4),(1,2,6),(1,6,5),(2,3,7),(2,7,6),(3,0,4),(3,4,7)]
    return v, t

def stl_ascii(mesh, name="part"):
    v, t = mesh
    out = [f"solid {name}"]
    for a, b, c in t:
        out += ["  facet normal 0 0 0", "    outer loop"]
        out += [f"      vertex {v[i][0]} {v[i][1]} {v[i][2]}" for i in (a, b, c)]
        out += ["    endloop", "  endfacet"]
    return "\n".join(out + [f"endsolid {name}", ""])

def stl_binary(mesh):
    v, t = mesh
    data = bytearray(b"blockplan bad-input catalogue".ljust(80, b" "))
    data += struct.pack("<I", len(t))
    for a, b, c in t:
        data += struct.pack("<3f", 0, 0, 0)
        for i in (a, b, c):
            data += struct.pack("<3f", *v[i])
        data += struct.pack("<H", 0)
    return bytes(data)

def assembly(name, parts, units="mm"):
    return {"name": name, "units": units, "gravity": [0, 0, -1],
            "parts": [{"name": n, "mesh": f"meshes/{n}.stl",
                       "pose": {"translation": [0, 0, 0], "rotation_xyzw": [0, 0, 0, 1]}} for n in parts]}

PLATE, BLOCK = box((0, 0, 0), (40, 40, 5)), box((10, 10, 5), (30, 30, 15))

def subdivided_box(lo, hi, n):
    """A box whose every face is an n × n grid of quads, two triangles each, outward."""
    verts, index, tris = [], {}, []
    def vid(p):
        key = tuple(round(c, 9) for c in p)
        if key not in index:
            index[key] = len(verts)
            verts.append(key)
        return index[key]
    for axis in range(3):
        for side in (0, 1):
            u, w = (axis + 1) % 3, (axis + 2) % 3
            for i in range(n):
                for j in range(n):
                    def corner(a, b):
                        p = [0.0, 0.0, 0.0]
                        p[axis] = hi[axis] if side else lo[axis]
                        p[u] = lo[u] + (hi[u] - lo[u]) * a / n
                        p[w] = lo[w] + (hi[w] - lo[w]) * b / n
                        return vid(p)
                    q = [corner(i, j), corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1)]
                    if not side:
                        q = q[::-1]
                    tris += [(q[0], q[1], q[2]), (q[0], q[2], q[3])]
    return verts, tris

def t_junction_box(lo, hi):
    """subdivided_box(lo, hi, 2) with its top face replaced by two triangles over the corners."""
    v, t = subdivided_box(lo, hi, 2)
    top = hi[2]
    keep = [tri for tri in t if not all(v[i][2] == top for i in tri)]
    c = [v.index((x, y, top)) for x, y in ((lo[0], lo[1]), (hi[0], lo[1]), (hi[0], hi[1]), (lo[0], hi[1]))]
    return v, keep + [(c[0], c[1], c[2]), (c[0], c[2], c[3])]

def jittered(mesh, noise):
    """Every triangle's corners stored apart, each moved by up to `noise` (float rounding in an export)."""
    import math
    v, t = mesh
    out_v, out_t = [], []
    for a, b, c in t:
        ids = []
        for i in (a, b, c):
            k = len(out_v)
            out_v.append(tuple(x + noise * math.sin(1.3 * k + 0.7 * d) for d, x in enumerate(v[i])))
            ids.append(k)
        out_t.append(tuple(ids))
    return out_v, out_t

def lathe(base, profile, segments):
    """A solid of revolution about the vertical axis through base: profile (r, z) points, r > 0 or on the axis."""
    import math
    verts, first = [], []
    for r, z in profile:
        first.append(len(verts))
        if r == 0:
            verts.append((base[0], base[1], base[2] + z))
        else:
            verts += [(base[0] + r * math.cos(2 * math.pi * k / segments), base[1] + r * math.sin(2 * math.pi * k / segments),
                       base[2] + z) for k in range(segments)]
    at = lambda i, k: first[i] if profile[i][0] == 0 else first[i] + k % segments
    tris = []
    for i in range(len(profile)):
        j = (i + 1) % len(profile)
        if profile[i][0] == 0 and profile[j][0] == 0:
            continue
        for k in range(segments):
            if profile[i][0]:
                tris.append((at(i, k), at(j, k), at(i, k + 1)))
            if profile[j][0]:
                tris.append((at(j, k), at(j, k + 1), at(i, k + 1)))
    signed = sum(verts[a][0] * (verts[b][1] * verts[c][2] - verts[b][2] * verts[c][1])
                 - verts[a][1] * (verts[b][0] * verts[c][2] - verts[b][2] * verts[c][0])
                 + verts[a][2] * (verts[b][0] * verts[c][1] - verts[b][1] * verts[c][0]) for a, b, c in tris)
    return verts, tris if signed > 0 else [(a, c, b) for a, b, c in tris]

def write(case, files, command, code, words, note, lines=1):
    d = HERE / case
    shutil.rmtree(d, ignore_errors=True)
    (d / "meshes").mkdir(parents=True)
    for rel, content in files.items():
        p = d / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        if content is None:  # a directory where a file should be
            p.mkdir(parents=True, exist_ok=True)
            (p / ".keep").write_text("a directory, not a mesh\n")
        elif isinstance(content, bytes):
            p.write_bytes(content)
        else:
            p.write_text(content if isinstance(content, str) else json.dumps(content, indent=2) + "\n")
    spec = {"what": note, "command": command, "exit": code, "words": words}
    if lines != 1:
        spec["lines"] = lines
    (d / "case.json").write_text(json.dumps(spec, indent=2) + "\n")

def two(case, block_file=None, block_mesh=BLOCK, doc=None, **kw):
    files = {"assembly.json": doc or assembly(case, ["plate", "block"]),
             "meshes/plate.stl": stl_ascii(PLATE, "plate")}
    files["meshes/block.stl"] = block_file if block_file is not None or "block_missing" in kw else stl_ascii(block_mesh, "block")
    if kw.get("block_missing"):
        del files["meshes/block.stl"]
    if kw.get("block_dir"):
        files["meshes/block.stl"] = None
    return files

STEP_HEAD = """ISO-10303-21;
HEADER;
FILE_DESCRIPTION(('{what}'),'2;1');
FILE_NAME('model.step','2026-12-17T00:00:00',(''),(''),'','','');
FILE_SCHEMA(('AUTOMOTIVE_DESIGN {{ 1 0 10303 214 1 1 1 1 }}'));
ENDSEC;
DATA;
#1=APPLICATION_CONTEXT('automotive design');
#2=PRODUCT_CONTEXT('',#1,'mechanical');
#5=PRODUCT_DEFINITION_CONTEXT('part definition',#1,'design');
"""
STEP_TAIL = "ENDSEC;\nEND-ISO-10303-21;\n"

def step_product(n, name):
    """A product and its definition: entities #n..#n+2, the definition #n+2."""
    return (f"#{n}=PRODUCT('{name}','{name}','',(#2));\n#{n+1}=PRODUCT_DEFINITION_FORMATION('','',#{n});\n"
            f"#{n+2}=PRODUCT_DEFINITION('design','',#{n+1},#5);\n")

STEP_WIRE = step_product(10, "wire") + """#13=PRODUCT_DEFINITION_SHAPE('','',#12);
#20=(LENGTH_UNIT()NAMED_UNIT(*)SI_UNIT(.MILLI.,.METRE.));
#21=(NAMED_UNIT(*)PLANE_ANGLE_UNIT()SI_UNIT($,.RADIAN.));
#22=(NAMED_UNIT(*)SI_UNIT($,.STERADIAN.)SOLID_ANGLE_UNIT());
#23=UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(1.E-07),#20,'distance_accuracy_value','');
#24=(GEOMETRIC_REPRESENTATION_CONTEXT(3)GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((#23))GLOBAL_UNIT_ASSIGNED_CONTEXT((#20,#21,#22))REPRESENTATION_CONTEXT('',''));
#30=CARTESIAN_POINT('',(0.,0.,0.));
#31=DIRECTION('',(1.,0.,0.));
#32=VECTOR('',#31,1.);
#33=LINE('',#30,#32);
#34=GEOMETRIC_CURVE_SET('',(#33));
#35=GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION('',(#34),#24);
#36=SHAPE_DEFINITION_REPRESENTATION(#13,#35);
"""

def step_cases():
    info = "info {dir}/model.step"
    write("step_not_step", {"model.step": stl_ascii(BLOCK, "block")}, info, 3, ["model.step", "not a STEP file"],
          "an STL file named .step")
    write("step_truncated", {"model.step": STEP_HEAD.format(what="cut off in its header")[:80]}, info, 3,
          ["model.step", "unreadable STEP file"], "a STEP file that ends inside its header")
    write("step_no_solid", {"model.step": STEP_HEAD.format(what="a product whose shape is one line") + STEP_WIRE + STEP_TAIL},
          info, 3, ["model.step", "holds no solid"], "a STEP file whose only product is a wireframe line")
    unknown = STEP_WIRE.replace("#34=GEOMETRIC_CURVE_SET", "#34=FREEFORM_SOLID_OF_THE_FUTURE").replace(
        "GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION", "ADVANCED_BREP_SHAPE_REPRESENTATION")
    write("step_unsupported_entity", {"model.step": STEP_HEAD.format(what="a solid of a type OCCT does not know") + unknown + STEP_TAIL},
          info, 3, ["model.step", "no solid OpenCASCADE can read", "1 unsupported entity", "#35"],
          "a B-rep representation whose item is an entity type OpenCASCADE does not know")
    cycle = (step_product(10, "outer") + step_product(20, "inner") +
             "#30=NEXT_ASSEMBLY_USAGE_OCCURRENCE('1','','',#12,#22,$);\n"
             "#31=NEXT_ASSEMBLY_USAGE_OCCURRENCE('2','','',#22,#12,$);\n")
    # AS1 damaged as a mail gateway damages files: 5 to 300 bytes replaced by STEP punctuation and
    # digits (random.Random(1)); OpenCASCADE dereferences a null direction left by a damaged entity
    import random
    as1 = bytearray((HERE.parent.parent / "data" / "real-cad" / "as1" / "as1_pe_203.stp").read_bytes())
    r = random.Random(1)
    for _ in range(r.randint(5, 300)):
        as1[r.randrange(len(as1))] = b"0123456789(),#=;.E-"[r.randrange(19)]
    write("step_damaged", {"model.step": bytes(as1)}, info, 3,
          ["model.step: OpenCASCADE crashed reading the STEP file (SIGSEGV): the file is damaged, or holds an entity "
           "it cannot read"],
          "AS1 with bytes replaced by STEP punctuation and digits: OpenCASCADE dereferences what a damaged entity "
          "left null; the child process that read it dies, blockplan does not")
    write("step_instance_cycle", {"model.step": STEP_HEAD.format(what="two products, each a component of the other") + cycle + STEP_TAIL},
          info, 3, ["model.step", "the instance tree has a cycle", "contains itself"],
          "two assemblies, each listing the other as a component")

def wrong_file_cases():
    """Files given where an assembly belongs that are something else: each is named for what it is."""
    write("assembly_is_mesh", {"meshes/block.stl": stl_ascii(BLOCK, "block")}, "info {dir}/meshes/block.stl", 3,
          ["block.stl", "this is a mesh, which is one part, not an assembly"], "one part's STL given as the assembly")
    write("assembly_is_mesh_by_content", {"meshes/block.txt": stl_ascii(BLOCK, "block")}, "info {dir}/meshes/block.txt", 3,
          ["block.txt", "this is a mesh"], "an ASCII STL under another extension, given as the assembly")
    write("directory_of_step", {"meshes/model.step": STEP_HEAD.format(what="a wire") + STEP_WIRE + STEP_TAIL},
          "info {dir}/meshes", 3, ["meshes", "but STEP file model.step", "give its path"],
          "a directory holding a STEP file, given as the assembly")
    write("directory_of_other_files", {"meshes/part.iges": "IGES is not read\n", "meshes/notes.txt": "notes\n"},
          "info {dir}/meshes", 3, ["meshes", "no .stl, .obj or .ply file", "(it has notes.txt, part.iges)"],
          "a directory of files blockplan does not read")

def rigid_cases():
    """Rigid groups (--rigid, assembly.json "rigid") that cannot be joined as given."""
    doc = assembly("rigid_unknown_part", ["plate", "block"])
    doc["rigid"] = [{"name": "cover", "parts": ["block", "lid"]}]
    write("rigid_unknown_part", two("rigid_unknown_part", doc=doc), "info {dir}", 3,
          ["assembly.json", "rigid group 'cover'", "no part is called 'lid'"],
          "a rigid group in assembly.json naming a part the assembly does not have")
    doc = assembly("rigid_not_a_list", ["plate", "block"])
    doc["rigid"] = {"name": "cover", "parts": ["plate", "block"]}
    write("rigid_not_a_list", two("rigid_not_a_list", doc=doc), "info {dir}", 3,
          ["assembly.json", "assembly.rigid: expected an array of groups, got object"],
          "assembly.json's rigid groups given as one object instead of a list")
    doc = assembly("rigid_part_in_two_groups", ["plate", "block"])
    doc["rigid"] = [{"name": "a", "parts": ["plate", "block"]}, {"name": "b", "parts": ["*"]}]
    write("rigid_part_in_two_groups", two("rigid_part_in_two_groups", doc=doc), "info {dir}", 3,
          ["rigid group 'b'", "'plate' is also in rigid group 'a'"], "one part in two rigid groups (one by a pattern)")
    write("rigid_one_part", two("rigid_one_part"), "info {dir} --rigid 'cover=b*'", 2,
          ["--rigid", "rigid group 'cover'", "one part only ('block')"],
          "a --rigid group whose pattern matches a single part: a group joins two or more")
    write("rigid_without_name", two("rigid_without_name"), "plan {dir} --rigid plate,block", 2,
          ["--rigid takes NAME=PART,PART", "not 'plate,block'"], "--rigid without the group's name")

def main():
    info = "info {dir}"
    step_cases()
    rigid_cases()
    wrong_file_cases()
    write("missing_mesh", two("missing_mesh", block_missing=True), info, 3, ["part 'block'", "mesh file not found"],
          "a part's mesh file does not exist")
    write("unreadable_file", two("unreadable_file", block_dir=True), info, 3, ["part 'block'", "not a regular file"],
          "a part's mesh path is a directory, which cannot be read as a file")
    full = stl_binary(BLOCK)
    write("truncated_binary_stl", two("truncated_binary_stl", block_file=full[:84 + 50 * 7 + 20]), info, 3,
          ["part 'block'", "truncated binary STL", "12 triangles"], "a binary STL that ends after 7 of its 12 triangles")
    solidworks = b"solid block, written by SolidWorks".ljust(80, b" ") + full[80:]
    write("truncated_binary_stl_solid_header", two("truncated_binary_stl_solid_header",
                                                   block_file=solidworks[:84 + 50 * 7 + 20]), info, 3,
          ["part 'block'", "truncated binary STL", "12 triangles"],
          "a binary STL whose 80-byte header begins with 'solid' (as SolidWorks writes them), cut short")
    write("text_not_stl", two("text_not_stl", block_file="Part list\nblock: 20 x 20 x 20 mm\n"), info, 3,
          ["part 'block'", "not an STL file", "it begins 'Part list'"], "a text file named .stl that is not an STL")
    v, t = BLOCK
    write("open_mesh", two("open_mesh", block_mesh=(v, t[:10])), info, 3,
          ["part 'block'", "open (non-watertight) mesh", "4 boundary edges in 1 opening", "needs 200 mm^2 to close"],
          "a box with one face missing: a real opening (14% of its surface), not a hole to fill")
    write("inverted_mesh", two("inverted_mesh", block_mesh=(v, [(a, c, b) for a, b, c in t])), info, 0,
          ["part 'block'", "inverted orientation"], "a box with every triangle wound inward: repaired (reversed) with a warning")
    write("nan_vertex", two("nan_vertex", block_file="solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex nan 1 0\n"
                                                      "vertex 0 1 0\nendloop\nendfacet\nendsolid x\n"),
          info, 3, ["part 'block'", "non-finite coordinate (NaN or infinity) at vertex 1"],
          "a vertex coordinate that is not a number")
    doc = assembly("degenerate_triangles", ["plate", "block"])
    doc["parts"][1]["mesh"] = "meshes/block.ply"
    ply = ["ply", "format ascii 1.0", "element vertex 8", "property float x", "property float y", "property float z",
           "element face 13", "property list uchar int vertex_indices", "end_header"]
    ply += [f"{x} {y} {z}" for x, y, z in v] + [f"3 {a} {b} {c}" for a, b, c in t] + ["3 0 1 0", ""]
    files = {"assembly.json": doc, "meshes/plate.stl": stl_ascii(PLATE, "plate"), "meshes/block.ply": "\n".join(ply)}
    write("degenerate_triangles", files, info, 0, ["part 'block'", "degenerate"],
          "a box with one triangle that repeats a corner: dropped with a warning")
    doc = assembly("duplicate_part_names", ["plate", "plate"])
    write("duplicate_part_names", {"assembly.json": doc, "meshes/plate.stl": stl_ascii(PLATE, "plate")}, info, 3,
          ["part 'plate'", "duplicate part name (parts 0 and 1)", "one part lies inside the other (placed twice"],
          "two parts with one name (one mesh, so also one placed on the other: two faults, both reported)", lines=2)
    write("part_inside_another", two("part_inside_another", block_mesh=box((10, 10, 1), (30, 30, 4))), info, 3,
          ["part 'plate'", "not a fit: one part lies inside the other"], "the block lies wholly inside the plate")
    write("faults_in_two_parts", two("faults_in_two_parts", doc=assembly("faults_in_two_parts", ["plate", "block", "lid"]))
          | {"meshes/block.stl": stl_ascii((v, t[:10]), "block"),
             "meshes/lid.stl": "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex nan 1 0\n"
                               "vertex 0 1 0\nendloop\nendfacet\nendsolid x\n"}, info, 3,
          ["part 'block'", "open (non-watertight) mesh", "part 'lid'", "non-finite"],
          "two broken parts: both are reported, one line each, before exit 3", lines=2)
    fine = subdivided_box((10, 10, 5), (30, 30, 15), 4)
    write("small_hole", two("small_hole", block_mesh=(fine[0], fine[1][:-1])), info, 0,
          ["part 'block'", "closed 1 small hole, adding 12.5 mm^2 of area"],
          "a finely meshed box missing one triangle (0.5% of its surface): closed with a warning")
    write("cracked_mesh", two("cracked_mesh", block_file=stl_ascii(jittered(BLOCK, 3e-6), "block")), info, 0,
          ["part 'block'", "welded 28 vertices that were within"],
          "a box whose corners differ by float noise from triangle to triangle: welded with a warning")
    write("t_junction", two("t_junction", block_mesh=t_junction_box((10, 10, 5), (30, 30, 15))), info, 0,
          ["part 'block'", "split 4 edges at vertices lying on them (T-junctions)"],
          "a box whose top is two triangles while its sides are cut at the middle: split with a warning")
    bolt_doc = assembly("fastened_joint", ["plate", "bolt", "nut"])
    write("fastened_joint", {"assembly.json": bolt_doc, "meshes/plate.stl": stl_ascii(PLATE, "plate"),
                             "meshes/bolt.stl": stl_ascii(lathe((20, 20, 5), [(0, 0), (6, 0), (6, 3), (3.0, 3), (3.0, 20), (0, 20)], 32), "bolt"),
                             "meshes/nut.stl": stl_ascii(lathe((20, 20, 8), [(2.8, 0), (7, 0), (7, 5), (2.8, 5)], 32), "nut")},
          info, 0, ["part 'bolt'", "fastened joint: 'bolt' and 'nut' share", "as a press-fit around the axis (0, 0, 1)"],
          "a pin in a nut whose bore is 0.2 mm under its radius: a fastened joint, with a warning")
    write("fastened_joint_refused", {"assembly.json": bolt_doc, "meshes/plate.stl": stl_ascii(PLATE, "plate"),
                                     "meshes/bolt.stl": stl_ascii(lathe((20, 20, 5), [(0, 0), (6, 0), (6, 3), (3.0, 3), (3.0, 20), (0, 20)], 32), "bolt"),
                                     "meshes/nut.stl": stl_ascii(lathe((20, 20, 8), [(2.8, 0), (7, 0), (7, 5), (2.8, 5)], 32), "nut")},
          "info {dir} --interference error", 3, ["part 'bolt'", "as a press-fit", "--interference error refuses fits"],
          "the same pin and nut with --interference error: refused")
    write("overlapping_parts", two("overlapping_parts", block_mesh=box((10, 10, 3), (30, 30, 15))), info, 3,
          ["part 'plate'", "'plate' and 'block' share 800 mm^3"], "the block sinks 2 mm into the plate")
    write("vanishing_part", two("vanishing_part"), "voxelize {dir} --resolution 12 --out {tmp}", 3,
          ["part 'plate'", "vanishes"], "a 5 mm plate at 12 mm voxels gets no voxel")
    write("grid_beyond_key_range", two("grid_beyond_key_range"), "voxelize {dir} --resolution 0.0001 --out {tmp}", 5,
          ["16-bit keys", "use --resolution"], "0.1 µm voxels over 40 mm need more than OctoMap's 65,536 keys per axis")
    write("memory_beyond_budget", two("memory_beyond_budget"),
          "voxelize {dir} --resolution 0.01 --memory-budget 1M --out {tmp}", 5, ["memory budget of 1 MiB", "use --resolution"],
          "10 µm voxels of both parts would need far more than a 1 MiB budget")
    write("dig_beyond_budget", two("dig_beyond_budget"), "dig {dir} --engine exact --memory-budget 100B", 5,
          ["the DIG of 2 parts would need about", "beyond the memory budget", "raise --memory-budget"],
          "the DIG's rows would not fit a 100-byte budget (exact engine: no voxels to refuse first)")
    files = two("json_number_overflow")
    files["assembly.json"] = json.dumps(assembly("json_number_overflow", ["plate", "block"]), indent=2).replace(
        '"translation": [\n          0,', '"translation": [\n          1e999,', 1)
    write("json_number_overflow", files, info, 3, ["assembly.json", "malformed JSON", "number overflow"],
          "a number beyond a double (found by fuzz_assembly_json: it escaped as a foreign exception)")
    ply = ["ply", "format ascii 1.0", "element vertex 8", "property float x", "property float y", "property float z",
           "element face 12", "property list uchar int vertex_indices", "end_header"]
    ply += [f"{x} {y} {z}" for x, y, z in v] + [f"3 {a} {b} {c}" for a, b, c in t]
    ply[9 + 8 + 2] = "3 0"  # the third face line ends early
    doc = assembly("ply_short_face_line", ["plate", "block"])
    doc["parts"][1]["mesh"] = "meshes/block.ply"
    write("ply_short_face_line", {"assembly.json": doc, "meshes/plate.stl": stl_ascii(PLATE, "plate"),
                                  "meshes/block.ply": "\n".join(ply) + "\n"}, info, 3,
          ["part 'block'", "malformed PLY", "line 20", "fewer numbers"],
          "a PLY face line with fewer numbers than announced (found by fuzz_mesh: VTK's reader crashed)")
    files = two("malformed_json")
    files["assembly.json"] = json.dumps(assembly("malformed_json", ["plate", "block"]), indent=2).replace('"parts"', "parts", 1)
    write("malformed_json", files, info, 3, ["assembly.json", "malformed JSON", "line"], "an unquoted key")
    doc = assembly("wrong_types", ["plate", "block"])
    doc["parts"][0]["pose"]["translation"][0] = "zero"
    write("wrong_types", two("wrong_types", doc=doc), info, 3,
          ["part 'plate'", "parts[0].pose.translation[0]: expected a number, got string"], "a coordinate given as a string")
    # infeasible (exit 4): the message says why each part stays
    outer, cavity = box((0, 0, 0), (40, 40, 40)), box((10, 10, 10), (30, 30, 30))
    shell = (outer[0] + cavity[0], outer[1] + [(a + 8, c + 8, b + 8) for a, b, c in cavity[1]])  # the cavity faces in
    write("sealed_part", {"assembly.json": assembly("sealed_part", ["box", "content"]),
                          "meshes/box.stl": stl_ascii(shell, "box"),
                          "meshes/content.stl": stl_ascii(box((12, 12, 10), (28, 28, 20)), "content")},
          "plan {dir} --stuck fail", 4, ["{box, content}: 'content' is blocked along all",
                                          "tried directions, first by 'box' after",
                                          "1 unit does not come apart by straight-line motion",
                                          "--stuck join (the default) plans each as one part"],
          "a block loose in a sealed cavity, stuck cores refused: blocked every way out; one short line for the core, "
          "one that says what --stuck join does", lines=2)
    doc = assembly("unknown_units", ["plate", "block"], units="furlongs")
    write("unknown_units", two("unknown_units", doc=doc), info, 3, ["unknown units 'furlongs'"], "units blockplan does not know")

def plan_cases(blockplan):
    """The two plan.json cases, planned by blockplan itself (the path given on the command line)."""
    for case in ("plan_of_another_assembly", "tampered_plan_step"):
        write(case, two(case), "", 0, [], "")
    good = HERE / "tampered_plan_step"
    subprocess.run([blockplan, "plan", str(good), "-q", "--out", str(good / "plan.json")], check=True)
    plan = json.loads((good / "plan.json").read_text())
    plan["steps"][0]["direction"] = [0, 0, -1]  # down, into the plate
    plan["timings"] = {}
    (good / "plan.json").write_text(json.dumps(plan, indent=2) + "\n")
    write_case_json(good, "verify {dir} {dir}/plan.json", 1, ["step 0"], "a plan whose first step was edited to move the block down into the plate")
    other = HERE / "plan_of_another_assembly"
    plan = json.loads((good / "plan.json").read_text())
    plan["assembly"] = "someone_else"
    plan["parts"] = ["base", "lid"]
    for step in plan["steps"]:
        step["moving"] = ["lid"]
    (other / "plan.json").write_text(json.dumps(plan, indent=2) + "\n")
    write_case_json(other, "verify {dir} {dir}/plan.json", 3, ["'lid'", "not for this assembly"],
                    "a plan of another assembly, whose parts this one does not have")
    write("plan_step_not_in_tree", two("plan_step_not_in_tree"), "", 0, [], "")
    broken = HERE / "plan_step_not_in_tree"
    plan = json.loads((good / "plan.json").read_text())
    plan["assembly"] = "plan_step_not_in_tree"
    plan["steps"][0]["moving"] = ["plate", "block"]  # the whole assembly: no set of the tree leaves that way
    (broken / "plan.json").write_text(json.dumps(plan, indent=2) + "\n")
    write_case_json(broken, "export {dir} {dir}/plan.json --gltf {dir}/plan.glb", 3,
                    ["plan.json", "step 0", "no subassembly of the plan's tree"],
                    "a plan whose step moves a set that is no node of its tree (export, view)")
    write("assembly_is_plan", {"plan.json": (good / "plan.json").read_text()}, "", 0, [], "")
    write_case_json(HERE / "assembly_is_plan", "plan {dir}/plan.json", 3,
                    ["plan.json", "this is a plan", "not an assembly"], "a plan.json given where the assembly belongs")

def tampered_cases(blockplan):
    """Wrong plan.json files, each made from blockplan's own plan of the motor driver (data/), each
    rejected by verify naming the step and the reason. The assembly is data/motor_driver itself."""
    product = json.loads((HERE.parents[1] / "data" / "motor_driver" / "assembly.json").read_text())
    for part in product["parts"]:
        part["mesh"] = "../../../data/motor_driver/" + part["mesh"]
    def case(name, plan, code, words, note, raw=None):
        d = HERE / name
        shutil.rmtree(d, ignore_errors=True)
        d.mkdir(parents=True)
        (d / "assembly.json").write_text(json.dumps(product, indent=2) + "\n")
        (d / "plan.json").write_text(raw if raw is not None else json.dumps(plan, indent=2) + "\n")
        write_case_json(d, "verify {dir} {dir}/plan.json", code, words, note)
    # planned on a copy outside the catalogue, its meshes by absolute path
    scratch = Path(tempfile.mkdtemp(prefix="blockplan-catalogue-"))
    here_product = json.loads(json.dumps(product))
    for part in here_product["parts"]:
        part["mesh"] = str((HERE / "x" / part["mesh"]).resolve())
    (scratch / "assembly.json").write_text(json.dumps(here_product, indent=2) + "\n")
    def planned(*flags):
        out = scratch / "plan.json"
        subprocess.run([blockplan, "plan", str(scratch), "-q", "--out", str(out), *flags], check=True)
        plan = json.loads(out.read_text())
        plan["timings"] = {}
        return plan
    good = planned()
    # the steps, as blockplan plans them today: 0 the cover with the motor and posts, 1 the motor on
    # its bracket off the cover, ...
    assert good["steps"][1]["moving"] == ["motor", "motor_bracket"], good["steps"][1]["moving"]
    p = json.loads(json.dumps(good))
    p["steps"][1]["direction"] = [-0.5773502691896258] * 3
    case("tampered_step_through_a_part", p, 1, ["invalid: step 1:", "it meets 'post_front'"],
         "step 1 turned to run the motor and its bracket through a post of the cover")
    p = json.loads(json.dumps(good))
    p["steps"][0]["direction"] = [-x for x in p["steps"][0]["direction"]]
    case("tampered_direction_reversed", p, 1, ["invalid: step 0:", "that direction pushes into it"],
         "step 0's direction reversed: the cover pushed into the bottom cover")
    p = json.loads(json.dumps(good))
    p["steps"].pop()
    case("tampered_step_dropped", p, 1, ["invalid: the plan is incomplete:", "is never taken apart"],
         "the last step dropped: two parts are never taken apart")
    p = json.loads(json.dumps(good))
    p["steps"][0], p["steps"][1] = p["steps"][1], p["steps"][0]
    case("tampered_steps_swapped", p, 1, ["invalid: step 0:", "{motor, motor_bracket} is locked"],
         "the first two steps swapped: the motor cannot leave before the cover over it")
    p = json.loads(json.dumps(good))
    p["steps"][0]["moving"] = p["steps"][0]["moving"] + p["steps"][0]["moving"][:1]
    case("tampered_part_named_twice", p, 1, ["invalid: step 0 names part 'top_cover' twice"],
         "a part named twice in one step")
    p = json.loads(json.dumps(good))
    p["steps"][2]["moving"] = ["flux_capacitor"]
    case("tampered_unknown_part", p, 3, ["plan.json", "step 2 moves part 'flux_capacitor'", "not for this assembly"],
         "a step moving a part the assembly does not have")
    text = json.dumps(good, indent=2)
    case("plan_truncated", None, 3, ["plan.json", "not valid JSON"], "a plan.json cut off halfway (a full disk)",
         raw=text[: len(text) // 2])
    p = planned("--rigid", "motor+bracket=motor,motor_bracket")
    p["joined"] = [{"name": "motor+bracket", "parts": ["motor", "motor_bracket"], "why": "interlocked",
                    "evidence": "'motor' is locked by its contact with 'motor_bracket': no direction is free"}]
    case("tampered_joined_unit", p, 1,
         ["invalid: joined unit 'motor+bracket' hides a separable part:", "leaves the rest of it along"],
         "a plan that claims the motor and its bracket do not come apart, which they do")
    shutil.rmtree(scratch)

def write_case_json(d, command, code, words, note):
    (d / "case.json").write_text(json.dumps({"what": note, "command": command, "exit": code, "words": words}, indent=2) + "\n")

if __name__ == "__main__":
    main()
    blockplan = sys.argv[1] if len(sys.argv) > 1 else str(HERE.parents[1] / "build" / "apps" / "blockplan")
    plan_cases(blockplan)
    tampered_cases(blockplan)

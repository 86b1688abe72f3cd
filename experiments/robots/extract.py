#!/usr/bin/env python3
"""Extracts the kinematics of the real robots of the IK benchmark from the pybullet package.

The pybullet wheel ships robot descriptions in `pybullet_data/`; this script keeps of each
only what the kinematics needs (the links' names and the joints' type, parent, child,
origin, axis and limits; no meshes, inertia, collision or transmission) and writes it here
as `<robot>.urdf`, with a header that names the source file, its SHA-256, the pybullet
version and the licence the source comes under. `sources.csv` lists the same facts, one
row per robot. Run it from a virtual environment with pybullet installed
(e.g. one with peers/trac_ik/requirements.txt installed):

    python3 experiments/robots/extract.py

The committed files are its output; `cargo test` reads them without Python or network.
"""
import csv
import hashlib
import sys
import xml.etree.ElementTree as ET
from importlib import metadata
from pathlib import Path

HERE = Path(__file__).resolve().parent

# name, source file inside pybullet_data, licence of the source (as stated beside it or in it)
ROBOTS = [
    ("kuka_iiwa", "kuka_iiwa/model.urdf",
     "BSD-3-Clause (Robert Krug & Todor Stoyanov, AASS Research Center, Orebro University; "
     "stated in the source file)"),
    ("franka_panda", "franka_panda/panda.urdf",
     "Apache-2.0 (franka_panda/LICENSE.txt of pybullet_data)"),
    ("xarm6", "xarm/xarm6_robot.urdf",
     "none stated in the file or beside it; distributed in the pybullet wheel, whose "
     "package licence is zlib"),
    ("a1", "a1/a1.urdf",
     "none stated in the file or beside it; distributed in the pybullet wheel, whose "
     "package licence is zlib"),
]

KEEP_JOINT_CHILDREN = ("parent", "child", "origin", "axis", "limit")


def kinematics_only(root: ET.Element) -> ET.Element:
    robot = ET.Element("robot", {"name": root.get("name", "robot")})
    for link in root.findall("link"):
        ET.SubElement(robot, "link", {"name": link.get("name")})
    for joint in root.findall("joint"):
        j = ET.SubElement(robot, "joint", {"name": joint.get("name"), "type": joint.get("type")})
        for tag in KEEP_JOINT_CHILDREN:
            e = joint.find(tag)
            if e is not None:
                ET.SubElement(j, tag, dict(e.attrib))
    return robot


def main() -> int:
    try:
        import pybullet_data  # noqa: F401  (the package's data directory)
    except ImportError:
        print("extract.py: pybullet is not installed (pip install pybullet==3.2.7)",
              file=sys.stderr)
        return 1
    data = Path(pybullet_data.getDataPath())
    version = metadata.version("pybullet")
    rows = []
    for name, rel, licence in ROBOTS:
        source = data / rel
        raw = source.read_bytes()
        sha = hashlib.sha256(raw).hexdigest()
        robot = kinematics_only(ET.fromstring(raw))
        ET.indent(robot)
        header = (
            f"<!-- The kinematics of pybullet_data/{rel} (pybullet {version}, SHA-256 {sha}),\n"
            f"     extracted by experiments/robots/extract.py: links, and joints' type, parent,\n"
            f"     child, origin, axis and limits only. Licence of the source: {licence}. -->\n"
        )
        text = '<?xml version="1.0"?>\n' + header + ET.tostring(robot, encoding="unicode") + "\n"
        (HERE / f"{name}.urdf").write_text(text)
        rows.append({"robot": name, "source": f"pybullet_data/{rel}", "pybullet": version,
                     "sha256": sha, "licence": licence})
        print(f"{name}: {len(robot.findall('joint'))} joints from {rel}")
    with open(HERE / "sources.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())

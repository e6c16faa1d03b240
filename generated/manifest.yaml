# btsynth check manifest: every file in this directory, where it comes from, and the
# regime each tree is verified under (see the manifest format in the README).
#   btsynth check generated/            regenerate every generated tree from its domain, diff
#                                       the XML and the SVG byte for byte, verify every tree
#   btsynth check generated/ --update   rewrite the generated trees, pictures and reports
# An entry without `verify:` is verified under the regime its domain asks for (its `verify:`
# block). A weaker regime is allowed only with `weaker_because:`, printed by every check.
domains: ../domains
trees:
  - tree: assembly_cell.backchain.xml
    domain: assembly_cell.yaml
    generate: {method: backchain}
    picture: assembly_cell.backchain.svg
  - tree: assembly_cell.planner.xml
    domain: assembly_cell.yaml
    generate: {method: planner, shape: rldc}
    picture: assembly_cell.planner.svg
    verify: {failures: none, disturbances: none}
    weaker_because: "a declared skill failure leads to a state that no step of the one plan covers, and the RLDC fails there (a dead end); and a disturbance leads to a state that no step of the one plan covers, and the RLDC fails there (a dead end); generate --complete plans from such states too"
  - tree: doors.backchain.xml
    domain: doors.yaml
    generate: {method: backchain}
    picture: doors.backchain.svg
  - tree: doors.planner.xml
    domain: doors.yaml
    generate: {method: planner, shape: rldc}
    picture: doors.planner.svg
    verify: {failures: none}
    weaker_because: "a declared skill failure leads to a state that no step of the one plan covers, and the RLDC fails there (a dead end)"
  - tree: drone_inspection.backchain.xml
    domain: drone_inspection.yaml
    generate: {method: backchain}
    picture: drone_inspection.backchain.svg
  - tree: drone_inspection.planner.xml
    domain: drone_inspection.yaml
    generate: {method: planner, shape: rldc}
    picture: drone_inspection.planner.svg
  - tree: hospital.backchain.xml
    domain: hospital.yaml
    generate: {method: backchain}
    picture: hospital.backchain.svg
  - tree: hospital.planner.xml
    domain: hospital.yaml
    generate: {method: planner, shape: rldc}
    picture: hospital.planner.svg
    verify: {disturbances: none}
    weaker_because: "a disturbance leads to a state that no step of the one plan covers, and the RLDC fails there (a dead end); generate --complete plans from such states too"
  - tree: pick_place.backchain.xml
    domain: pick_place.yaml
    generate: {method: backchain}
    picture: pick_place.backchain.svg
  - tree: pick_place.planner.xml
    domain: pick_place.yaml
    generate: {method: planner, shape: rldc}
    picture: pick_place.planner.svg
    verify: {disturbances: none}
    weaker_because: "a disturbance leads to a state that no step of the one plan covers, and the RLDC fails there (a dead end); generate --complete plans from such states too"
  - tree: warehouse.backchain.xml
    domain: warehouse.yaml
    generate: {method: backchain}
    picture: warehouse.backchain.svg
  - tree: warehouse.planner.xml
    domain: warehouse.yaml
    generate: {method: planner, shape: rldc}
    picture: warehouse.planner.svg
    verify: {disturbances: none}
    weaker_because: "a disturbance leads to a state that no step of the one plan covers, and the RLDC fails there (a dead end); generate --complete plans from such states too"
  - tree: blocksworld-sussman.backchain.xml
    domain: [pddl/blocksworld/domain.pddl, pddl/blocksworld/sussman.pddl]
    generate: {method: backchain}
    picture: blocksworld-sussman.backchain.svg
  - tree: blocksworld-sussman.planner.xml
    domain: [pddl/blocksworld/domain.pddl, pddl/blocksworld/sussman.pddl]
    generate: {method: planner, shape: rldc}
    picture: blocksworld-sussman.planner.svg
# `btsynth compare --markdown` (200 runs, seed 1): holds timings, so check never diffs it
reports:
  - report: assembly_cell.compare.md
    domain: assembly_cell.yaml
  - report: doors.compare.md
    domain: doors.yaml
  - report: drone_inspection.compare.md
    domain: drone_inspection.yaml
  - report: hospital.compare.md
    domain: hospital.yaml
  - report: pick_place.compare.md
    domain: pick_place.yaml
  - report: warehouse.compare.md
    domain: warehouse.yaml
  - report: blocksworld-sussman.compare.md
    domain: [pddl/blocksworld/domain.pddl, pddl/blocksworld/sussman.pddl]

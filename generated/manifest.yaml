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
    generate: {method: planner, shape: rldc, robust: true}
    picture: assembly_cell.planner.svg
  - tree: doors.backchain.xml
    domain: doors.yaml
    generate: {method: backchain}
    picture: doors.backchain.svg
  - tree: doors.planner.xml
    domain: doors.yaml
    generate: {method: planner, shape: rldc, robust: true}
    picture: doors.planner.svg
  - tree: drone_inspection.backchain.xml
    domain: drone_inspection.yaml
    generate: {method: backchain}
    picture: drone_inspection.backchain.svg
  - tree: drone_inspection.planner.xml
    domain: drone_inspection.yaml
    generate: {method: planner, shape: rldc, robust: true}
    picture: drone_inspection.planner.svg
  - tree: hospital.backchain.xml
    domain: hospital.yaml
    generate: {method: backchain}
    picture: hospital.backchain.svg
  - tree: hospital.planner.xml
    domain: hospital.yaml
    generate: {method: planner, shape: rldc, robust: true}
    picture: hospital.planner.svg
  - tree: office_delivery.backchain.xml
    domain: office_delivery.yaml
    generate: {method: backchain}
    picture: office_delivery.backchain.svg
  - tree: office_delivery.planner.xml
    domain: office_delivery.yaml
    generate: {method: planner, shape: rldc, robust: true}
    picture: office_delivery.planner.svg
  - tree: pick_place.backchain.xml
    domain: pick_place.yaml
    generate: {method: backchain}
    picture: pick_place.backchain.svg
  - tree: pick_place.planner.xml
    domain: pick_place.yaml
    generate: {method: planner, shape: rldc, robust: true}
    picture: pick_place.planner.svg
  - tree: warehouse.backchain.xml
    domain: warehouse.yaml
    generate: {method: backchain}
    picture: warehouse.backchain.svg
  - tree: warehouse.planner.xml
    domain: warehouse.yaml
    generate: {method: planner, shape: rldc, robust: true}
    picture: warehouse.planner.svg
  - tree: blocksworld-sussman.backchain.xml
    domain: [pddl/blocksworld/domain.pddl, pddl/blocksworld/sussman.pddl]
    generate: {method: backchain}
    picture: blocksworld-sussman.backchain.svg
  - tree: blocksworld-sussman.planner.xml
    domain: [pddl/blocksworld/domain.pddl, pddl/blocksworld/sussman.pddl]
    generate: {method: planner, shape: rldc, robust: true}
    picture: blocksworld-sussman.planner.svg
  - tree: hand/pick_place.retry_sequence.xml   # hand-written: verified, never regenerated
    domain: pick_place.yaml
    verify: {disturbances: none}
    weaker_because: "a good-weather sequence with a grasp retry: it withstands missed grasps, not people moving the box or a draining battery"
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
  - report: office_delivery.compare.md
    domain: office_delivery.yaml
  - report: pick_place.compare.md
    domain: pick_place.yaml
  - report: warehouse.compare.md
    domain: warehouse.yaml
  - report: blocksworld-sussman.compare.md
    domain: [pddl/blocksworld/domain.pddl, pddl/blocksworld/sussman.pddl]

# btsynth check manifest: every file in this directory, where it comes from, and the
# regime each tree is verified under. `btsynth check generated/` regenerates every generated
# tree from its domain, diffs the XML byte for byte and verifies every tree;
# `btsynth check generated/ --update` rewrites the generated trees, pictures and compare
# reports. Entries without `verify:` are verified under the regime their domain asks for
# (its `verify:` block); a weaker regime is stated here with the reason.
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
    verify: {failures: none}
    weaker_because: "an RLDC does not retry: when a skill fails as declared, its step fails and no lower step's condition holds, so the root fails (a dead end); verified with skills that always succeed"
  - tree: doors.backchain.xml
    domain: doors.yaml
    generate: {method: backchain}
    picture: doors.backchain.svg
  - tree: doors.planner.xml
    domain: doors.yaml
    generate: {method: planner, shape: rldc}
    picture: doors.planner.svg
    verify: {failures: none}
    weaker_because: "an RLDC does not retry: when a skill fails as declared, its step fails and no lower step's condition holds, so the root fails (a dead end); verified with skills that always succeed"
  - tree: drone_inspection.backchain.xml
    domain: drone_inspection.yaml
    generate: {method: backchain}
    picture: drone_inspection.backchain.svg
  - tree: drone_inspection.planner.xml
    domain: drone_inspection.yaml
    generate: {method: planner, shape: rldc}
    picture: drone_inspection.planner.svg
    verify: {failures: none}
    weaker_because: "an RLDC does not retry: when a skill fails as declared, its step fails and no lower step's condition holds, so the root fails (a dead end); verified with skills that always succeed"
  - tree: hospital.backchain.xml
    domain: hospital.yaml
    generate: {method: backchain}
    picture: hospital.backchain.svg
  - tree: hospital.planner.xml
    domain: hospital.yaml
    generate: {method: planner, shape: rldc}
    picture: hospital.planner.svg
    verify: {failures: none}
    weaker_because: "an RLDC does not retry: when a skill fails as declared, its step fails and no lower step's condition holds, so the root fails (a dead end); verified with skills that always succeed"
  - tree: pick_place.backchain.xml
    domain: pick_place.yaml
    generate: {method: backchain}
    picture: pick_place.backchain.svg
  - tree: pick_place.planner.xml
    domain: pick_place.yaml
    generate: {method: planner, shape: rldc}
    picture: pick_place.planner.svg
    verify: {failures: none, disturbances: none}
    weaker_because: "an RLDC does not retry, so a declared skill failure ends in a dead end; and a disturbance can lead to a state that no step of the one plan covers (generate --complete covers them); verified in good weather: skills always succeed, no disturbances"
  - tree: warehouse.backchain.xml
    domain: warehouse.yaml
    generate: {method: backchain}
    picture: warehouse.backchain.svg
  - tree: warehouse.planner.xml
    domain: warehouse.yaml
    generate: {method: planner, shape: rldc}
    picture: warehouse.planner.svg
    verify: {failures: none, disturbances: none}
    weaker_because: "an RLDC does not retry, so a declared skill failure ends in a dead end; and a disturbance can lead to a state that no step of the one plan covers (generate --complete covers them); verified in good weather: skills always succeed, no disturbances"
  - tree: blocksworld-sussman.backchain.xml
    domain: [pddl/blocksworld/domain.pddl, pddl/blocksworld/sussman.pddl]
    generate: {method: backchain}
    picture: blocksworld-sussman.backchain.svg
  - tree: blocksworld-sussman.planner.xml
    domain: [pddl/blocksworld/domain.pddl, pddl/blocksworld/sussman.pddl]
    generate: {method: planner, shape: rldc}
    picture: blocksworld-sussman.planner.svg
reports:   # `btsynth compare` Markdown (runs 200, seed 1): holds timings, so check never diffs it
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

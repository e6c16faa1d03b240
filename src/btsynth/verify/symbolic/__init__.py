"""The symbolic convergence verifier: the closed loop of docs/design.md (one tick,
convergence) over binary decision diagrams instead of one configuration at a time.

- `worlds`: the BDD manager, one variable per fluent atom and a binary memory id;
- `tick`: the tree's tick computed from its structure, as branches (a guard over the
  world, the bits it sets and clears, the root status, the memory after, the outcome
  choices);
- `model`: the closed loop as grouped relations (ticks, nominal ticks, disturbances,
  skill moves) with forward images and backward pre-images;
- `engine`: reachability, the convergence rule, exact counts and one shortest
  counterexample, as a `Verification` like the explicit engine's;
- `engines`: the choice between the explicit and the symbolic engine.
"""

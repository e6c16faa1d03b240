# The Sussman anomaly in the YAML spec language: blocksworld with three blocks.
# C sits on A, B is on the table; the goal is the tower A on B on C. Reaching the goal atoms
# one at a time, in either order, undoes the first one.
# (`on_block` rather than `on`: YAML 1.1 reads a bare `on:` key as the boolean true.)
domain: blocksworld
types: [block]
objects:
  block: [a, b, c]
predicates:
  on_block: {x: block, y: block}
  on_table: {x: block}
  clear: {x: block}
  hand_empty: {}
  holding: {x: block}
  different: {x: block, y: block}     # static
skills:
  PickUp:
    parameters: {x: block}
    preconditions: [clear(x), on_table(x), hand_empty]
    effects: [holding(x), not on_table(x), not clear(x), not hand_empty]
  PutDown:
    parameters: {x: block}
    preconditions: [holding(x)]
    effects: [on_table(x), clear(x), hand_empty, not holding(x)]
  Stack:
    parameters: {x: block, y: block}
    preconditions: [holding(x), clear(y), different(x, y)]
    effects: [on_block(x, y), clear(x), hand_empty, not holding(x), not clear(y)]
  Unstack:
    parameters: {x: block, y: block}
    preconditions: [on_block(x, y), clear(x), hand_empty, different(x, y)]
    effects: [holding(x), clear(y), not on_block(x, y), not clear(x), not hand_empty]
initial: [on_block(c, a), on_table(a), on_table(b), clear(c), clear(b), hand_empty,
          different(a, b), different(a, c), different(b, a), different(b, c),
          different(c, a), different(c, b)]
goal: [on_block(a, b), on_block(b, c)]

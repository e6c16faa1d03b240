"""A real PDDL planner through unified-planning, and its plan as a tree."""

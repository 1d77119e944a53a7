# Thesis Table 4.2, case 4: diagonal symmetry: the unit-vector method gets stuck, the obstacle method separates them.
# Two point robots and one circular obstacle of radius 1.5, planned with the thesis'
# constants (preset thesis2015). Headings point from start to goal; the point model
# ignores them while planning.
name: thesis-case-4
world:
  obstacles:
    - {circle: {center: [1, 1], radius: 1.5}}
vehicles:
  - name: r1
    start: [0, -5, 90]
    goal:  [0, 5, 90]
    model: point
  - name: r2
    start: [-5, 0, 0]
    goal:  [5, 0, 0]
    model: point
# The thesis judged its cases after the first 1000 iterations (section 4.3); at the
# preset's threshold of 0.1 the optimisation stops while the last step into the goal is
# still several metres long, so these files ask for 0.001 (or 1000 iterations).
planner: {preset: thesis2015, grad_tolerance: 0.001}

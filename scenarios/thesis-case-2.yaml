# Thesis Table 4.2, case 2: symmetric starts and goals, obstacle shifted slightly to the right.
# Two point robots and one circular obstacle of radius 1.5, planned with the thesis'
# constants (preset thesis2015). Headings point from start to goal; the point model
# ignores them while planning.
name: thesis-case-2
world:
  obstacles:
    - {circle: {center: [1, 3], radius: 1.5}}
vehicles:
  - name: r1
    start: [-5, -5, 45]
    goal:  [7, 7, 45]
    model: point
  - name: r2
    start: [5, -5, 135]
    goal:  [-7, 7, 135]
    model: point
# The thesis judged its cases after the first 1000 iterations (section 4.3); at the
# preset's threshold of 0.1 the optimisation stops while the last step into the goal is
# still several metres long, so these files ask for 0.001 (or 1000 iterations).
planner: {preset: thesis2015, grad_tolerance: 0.001}

# The built-in default scenario (`fleetbed run` with no file): a container yard.
# Three rows of container stacks (boxes of 8 m x 2.6 m) leave two east-west lanes at
# y = +3 and y = -3 and two north-south lanes at x = -5.5 and x = +5.5. Four AGVs drive
# through the yard; every route crosses two others, and on straight lines at constant
# speed all four pairs would reach their crossing at the same moment: the plan must
# separate them in time or in space.
name: port-terminal
world:
  bounds: [-20, -12, 20, 12]
  obstacles:
    - {box: {center: [-11, 6], size: [8, 2.6]}}
    - {box: {center: [0, 6], size: [8, 2.6]}}
    - {box: {center: [11, 6], size: [8, 2.6]}}
    - {box: {center: [-11, 0], size: [8, 2.6]}}
    - {box: {center: [0, 0], size: [8, 2.6]}}
    - {box: {center: [11, 0], size: [8, 2.6]}}
    - {box: {center: [-11, -6], size: [8, 2.6]}}
    - {box: {center: [0, -6], size: [8, 2.6]}}
    - {box: {center: [11, -6], size: [8, 2.6]}}
vehicles:
  - {name: agv1, start: [-18, 3, 0], goal: [18, 3, 0], model: agv}
  - {name: agv2, start: [18, -3, 180], goal: [-18, -3, 180], model: agv}
  - {name: agv3, start: [-5.5, 10, -90], goal: [-5.5, -10, -90], model: agv}
  - {name: agv4, start: [5.5, -10, 90], goal: [5.5, 10, 90], model: agv}
planner: {preset: default}

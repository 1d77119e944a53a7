"""fleetbed.Scenario, ScenarioError and generate(): the loader's checks and messages."""

import fleetbed
import pytest


def agv(name, start, goal):
    return {"name": name, "start": start, "goal": goal, "model": "agv"}


GOOD = {
    "name": "two-agvs",
    "world": {"bounds": [-10, -10, 10, 10], "obstacles": [{"circle": {"center": [0, 5],
                                                                      "radius": 1}}]},
    "vehicles": [agv("a", [-5, 0, 0], [5, 0, 0]), agv("b", [5, -3, 180], [-5, -3, 180])],
}


def test_from_file_reads_the_file(scenario_path):
    s = fleetbed.Scenario.from_file(scenario_path("thesis-case-4.yaml"))
    assert s.name == "thesis-case-4"
    assert s.vehicles == ["r1", "r2"]
    assert s.source.endswith("thesis-case-4.yaml")


def test_from_dict_and_to_dict_round_trip():
    s = fleetbed.Scenario.from_dict(GOOD)
    assert s.vehicles == ["a", "b"]
    d = s.to_dict()
    # Every default is written out, with its type.
    assert d["vehicles"][1]["start"][:2] == [5, -3]
    assert abs(d["vehicles"][1]["start"][2]) == 180
    assert isinstance(d["planner"]["eta"], (int, float))
    assert isinstance(d["planner"]["walls"], bool)
    assert d["world"]["obstacles"][0]["circle"]["radius"] == 1
    again = fleetbed.Scenario.from_dict(d)
    assert again.to_yaml() == s.to_yaml()


def test_from_dict_is_the_loader_of_yaml_text():
    s = fleetbed.Scenario.from_dict(GOOD)
    assert s.to_yaml() == fleetbed.Scenario.from_yaml(s.to_yaml()).to_yaml()


def bad(**changes):
    d = {k: v for k, v in GOOD.items()}
    d["vehicles"] = [dict(v) for v in GOOD["vehicles"]]
    for path, value in changes.items():
        target = d
        keys = path.split("__")
        for key in keys[:-1]:
            target = target[int(key)] if isinstance(target, list) else target[key]
        last = keys[-1]
        if isinstance(target, list):
            target[int(last)] = value
        else:
            target[last] = value
    return d


@pytest.mark.parametrize(
    "d, key",
    [
        (bad(colour="red"), "colour"),
        (bad(vehicles__1__start="east"), "vehicles[1].start"),
        (bad(vehicles__0__model={"length": -1.0, "width": 0.7, "wheelbase": 0.8,
                                 "max_steer_deg": 35, "max_speed": 1.5}),
         "vehicles[0].model.length"),
        (bad(vehicles__0__goal=[0, 5, 0]), "vehicles[0].goal"),  # inside the obstacle
        (bad(vehicles__0__model="hovercraft"), "vehicles[0].model"),
        (bad(planner={"eta": "fast"}), "planner.eta"),
    ],
)
def test_bad_dicts_raise_with_the_key_named(d, key):
    with pytest.raises(fleetbed.ScenarioError) as raised:
        fleetbed.Scenario.from_dict(d)
    error = raised.value
    assert error.key == key
    assert error.file == "<dict>"
    assert error.line is not None and error.line > 0
    assert key in str(error) and error.message in str(error)
    assert isinstance(error, ValueError)


def test_a_missing_file_names_it():
    with pytest.raises(fleetbed.ScenarioError) as raised:
        fleetbed.Scenario.from_file("/nonexistent/scenario.yaml")
    assert raised.value.file == "/nonexistent/scenario.yaml"


def test_overrides_are_the_command_lines():
    s = fleetbed.Scenario.from_dict(GOOD)
    o = s.with_overrides(preset="thesis2015", sets=["planner.eta=50"])
    assert o.to_dict()["planner"]["eta"] == 50
    assert o.to_dict()["planner"]["distance"] == "center"
    assert s.to_dict()["planner"]["eta"] == 100  # the original is unchanged
    with pytest.raises(fleetbed.ScenarioError, match="planner.bogus"):
        fleetbed.plan(s, set={"planner.bogus": 1})
    with pytest.raises(TypeError, match="colour"):
        fleetbed.plan(s, colour="red")


def test_generate_is_seeded_and_checks_its_keys(cli):
    a = fleetbed.generate("antipodal", seed=3, vehicles=5, radius=9)
    b = fleetbed.generate("antipodal", seed=3, vehicles=5, radius=9)
    assert a.to_yaml() == b.to_yaml()
    assert len(a.vehicles) == 5
    # The same scenario as `fleetbed generate` (whose file adds comment lines).
    text = cli("generate", "antipodal", "--seed", 3, "--vehicles", 5, "--set", "radius=9").stdout
    assert fleetbed.Scenario.from_yaml(text).to_yaml() == a.to_yaml()
    with pytest.raises(fleetbed.ScenarioError, match="wingspan"):
        fleetbed.generate("antipodal", wingspan=3)
    with pytest.raises(fleetbed.ScenarioError, match="teleport"):
        fleetbed.generate("teleport")

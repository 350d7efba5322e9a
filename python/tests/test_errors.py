"""Bad input raises ModelFileError / ModelError (ValueError subclasses) with the
command line's one-line message; a failed step is a result."""

import subprocess

import pytest

import hamilton

BAD_MASS = """name: bad
bodies:
  - name: particle
    type: particle
    mass: -1.0
    position: [0, 0, 0]
"""


def test_bad_file_names_file_line_and_column_as_the_cli_does(tmp_path, multibody_sim):
    path = tmp_path / "bad.yaml"
    path.write_text(BAD_MASS)
    with pytest.raises(hamilton.ModelFileError) as info:
        hamilton.Simulation.load(path)
    e = info.value
    assert isinstance(e, hamilton.ModelError) and isinstance(e, ValueError)
    assert e.file == str(path)
    assert (e.line, e.column) == (5, 11)          # `-1.0` on line 5, column 11
    assert "mass" in e.field
    assert str(e).startswith(f"{path}:5:11: ")
    assert "\n" not in str(e)
    cli = subprocess.run([multibody_sim, "check", str(path)], capture_output=True, text=True)
    assert cli.returncode != 0
    assert cli.stderr.strip() == f"multibody-sim check: error: {e}"


def test_string_model_errors_name_the_label():
    with pytest.raises(hamilton.ModelFileError) as info:
        hamilton.load_yaml_string(BAD_MASS, source="inline-model")
    assert info.value.file == "inline-model"
    assert str(info.value).startswith("inline-model:5:11: ")


def test_missing_file():
    with pytest.raises(hamilton.ModelFileError, match="no_such_model.yaml"):
        hamilton.load_model("no_such_model.yaml")


def test_misuse_is_a_model_error(models):
    sim = hamilton.Simulation.load(models / "bowl.yaml")
    with pytest.raises(hamilton.ModelError, match="no body named 'ball'"):
        sim.body_state("ball")
    with pytest.raises(hamilton.ModelError, match="no joint named 'hinge'"):
        sim.reaction("hinge")
    with pytest.raises(ValueError, match="non-zero"):
        sim.step(0.0)
    with pytest.raises(hamilton.ModelError, match="no joint coordinates"):
        sim.joint_state("bowl")
    with pytest.raises(TypeError, match="unknown option 'dtt'"):
        hamilton.Simulation.load(models / "bowl.yaml", dtt=0.1)
    with pytest.raises(TypeError, match="unknown option 'duration'"):   # simulate()'s, not here
        hamilton.Simulation.load(models / "bowl.yaml", duration=1.0)
    with pytest.raises(ValueError, match="duration must be a positive"):
        hamilton.simulate(models / "bowl.yaml", duration=-1.0)
    with pytest.raises(hamilton.ModelError, match="unknown scheme|scheme"):
        hamilton.Simulation.load(models / "bowl.yaml", scheme="rk4")


def test_a_failed_step_is_a_result(models):
    # The midpoint scheme lets the bowl's energy grow (the paper's failure);
    # with a limit of the whole energy scale the run stops as diverged.
    sim = hamilton.Simulation.load(models / "bowl.yaml", scheme="midpoint", energy_limit=1.0)
    result = sim.run(5.0)
    assert not result.completed
    assert result.last.status == hamilton.StepStatus.Diverged
    assert result.last.reason.startswith("energy diverged: |dE| = ")
    assert result.last.reason.endswith("(step 4202)")
    assert result.steps == 4201 and sim.steps() == 4202

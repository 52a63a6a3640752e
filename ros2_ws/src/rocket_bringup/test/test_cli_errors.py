"""The CLI's one error path: a user-caused failure anywhere in a command is one message and exit 2; anything
else is a bug, shown with its traceback and a line saying so (exit 1)."""
import pytest

from rocket_bringup import cli


@pytest.mark.parametrize("error", ["rocket_aero.database.AeroDatabaseError", "rocket_dynamics.motor.MotorFileError",
                                   "rocket_core.sounding.SoundingError", "rocket_bringup.replay.ReplayError",
                                   "rocket_core.config.ConfigError", "rocket_core.config_tools.OverrideError"])
def test_a_user_caused_failure_is_one_message_and_exit_2(monkeypatch, capsys, error):
    import importlib
    module, name = error.rsplit(".", 1)
    cls = getattr(importlib.import_module(module), name)

    def fail(argv):
        raise cls("wind.csv line 3: speed 'x' is not a number; accepted: m/s")
    monkeypatch.setattr(cli, "_main", fail)
    assert cli.main([]) == 2
    err = capsys.readouterr().err
    assert err == "rocket-twin: wind.csv line 3: speed 'x' is not a number; accepted: m/s\n"


def test_a_bug_is_shown_with_its_traceback_and_said_to_be_one(monkeypatch, capsys):
    def fail(argv):
        return {}["missing"]
    monkeypatch.setattr(cli, "_main", fail)
    assert cli.main([]) == cli.EXIT_BUG == 1
    err = capsys.readouterr().err
    assert "Traceback (most recent call last)" in err and "KeyError: 'missing'" in err
    assert err.rstrip().endswith("please report them with the command you ran")
    assert "a bug in rocket-twin, not a fault in your input" in err


def test_the_commands_still_run_through_it(capsys):
    assert cli.main(["validate"]) == 0
    assert "valid (" in capsys.readouterr().out

"""`--help` of every command: every option described with its default, the glossary linked;
`btsynth --version`."""

from __future__ import annotations

import argparse

import pytest

from btsynth import __version__
from btsynth_cli.main import build_parser, main


def _commands() -> dict[str, argparse.ArgumentParser]:
    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return dict(sub.choices)


COMMANDS = _commands()


def test_every_command_is_listed():
    assert set(COMMANDS) == {"validate", "generate", "verify", "simulate", "compare", "render",
                             "show", "export-pddl", "check", "scaffold", "run"}


@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_every_option_has_a_description_and_its_default(name):
    for action in COMMANDS[name]._actions:
        if isinstance(action, argparse._HelpAction):
            continue
        assert action.help, f"{name} {action.dest}: no description"
        if action.option_strings:
            text = action.help
            assert "default" in text or "required" in text, \
                f"{name} {'/'.join(action.option_strings)}: no default stated: {text}"


@pytest.mark.parametrize("name", ["verify", "simulate", "generate"])
def test_regime_defaults_say_the_domains_verify_block_wins(name):
    for action in COMMANDS[name]._actions:
        if action.dest in ("start", "failures", "disturbances"):
            assert "default: the domain's verify: block, else" in action.help


@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_help_points_to_the_glossary(name, capsys):
    assert main([name, "--help"]) == 0
    assert "docs/glossary.md" in capsys.readouterr().out


def test_compare_help_names_what_the_output_holds(capsys):
    assert main(["compare", "--help"]) == 0
    text = " ".join(capsys.readouterr().out.split())
    for part in ("five trees", "backward chaining made robust from every state",
                 "good-weather sequence", "region of attraction", "recommendation",
                 "worst-case ticks", "success rate"):
        assert part in text


def test_version(capsys):
    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"btsynth {__version__}"

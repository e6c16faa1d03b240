"""Keeps unified-planning's engine credits out of the captured output: UP keeps the stream it
was handed first, which pytest closes after the test that first printed credits."""

from unified_planning.environment import get_environment

get_environment().credits_stream = None

"""bgc.interrupts: a Ctrl-C remembered for one run is forgotten when its handled() block ends,
so that a later run in the same process (outside handled(), as a notebook or a script calls
run_prepared) is not marked interrupted by it."""
from __future__ import annotations

import os
import signal
import time
from pathlib import Path

from bgc import interrupts
from bgc.simulate import prepare, run_prepared

SCENARIO = Path(__file__).resolve().parents[2] / "models" / "quarter_car_bump.yaml"


def _sigint_while_deferred():
    """A real SIGINT to this process while results are being built: only the flag is set."""
    with interrupts.deferred():
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(0.05)   # the handler runs at the next bytecode, here


def test_a_handled_sigint_does_not_mark_a_later_run_outside_handled():
    with interrupts.handled():
        _sigint_while_deferred()
        assert interrupts.requested()
    assert not interrupts.requested()
    result, outcome = run_prepared(prepare(SCENARIO, t_end=0.05))
    assert outcome.status == "success", outcome.message
    assert result.provenance["success"] is True


def test_the_flag_lasts_until_the_outermost_handled_block_ends():
    """Nested blocks (a sweep around its runs): the inner end keeps the outer run's Ctrl-C."""
    with interrupts.handled():
        with interrupts.handled():
            _sigint_while_deferred()
        assert interrupts.requested()
    assert not interrupts.requested()


def test_a_run_inside_handled_after_the_sigint_is_still_marked():
    """The fix must not hide the Ctrl-C from the run it belongs to."""
    with interrupts.handled():
        prep = prepare(SCENARIO, t_end=0.05)
        _sigint_while_deferred()
        result, outcome = run_prepared(prep)
    assert outcome.status == "interrupted"
    assert result.provenance["success"] is False

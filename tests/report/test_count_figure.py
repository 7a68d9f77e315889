"""The campaign page's figure of a whole-number quantity (the bounces): its limit is drawn
between the last count allowed and the first refused, so no line covers a bar, and its
panels show the first count beyond the limit even when no run reached it."""

import numpy as np
import pytest

from autoland.batch.figures import count_limit_lines, count_span, distribution_figure


def test_a_count_limit_lies_between_the_allowed_and_the_refused_counts():
    assert count_limit_lines([("max", 0.0)]) == [0.5]
    assert count_limit_lines([("min", 2.0), ("max", 4.0)]) == [1.5, 4.5]


@pytest.mark.parametrize("values, limits, span", [
    (np.zeros(40), [("max", 0.0)], (-0.5, 1.5)),          # every run at 0: 1 still shown
    (np.array([0.0, 0.0, 3.0]), [("max", 0.0)], (-0.5, 3.5)),
    (np.array([2.0, 3.0]), [("min", 2.0)], (0.5, 3.5)),
    (np.array([]), [("max", 0.0)], (-0.5, 1.5)),
])
def test_the_panels_span_every_count_and_the_first_beyond_each_limit(values, limits, span):
    assert count_span(values, limits) == span


def test_the_figure_is_written(tmp_path):
    path = distribution_figure([0] * 38 + [1, 2], [("max", 0.0)], "touchdown bounces [count]",
                               tmp_path / "bounces.png", counts=True)
    assert path.stat().st_size > 1000 and path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"

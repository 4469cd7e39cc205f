"""The figures' style leaves matplotlib's global state alone: importing the analysis sets no backend, loads no
pyplot and changes no rcParams (a notebook keeps its inline figures), and a figure still comes out styled."""
import subprocess
import sys

import numpy as np

from analysis import style


def test_importing_the_analysis_changes_no_global_matplotlib_state():
    code = ("import matplotlib, sys; before = dict(matplotlib.rcParams); backend = matplotlib.rcParams._get_backend_or_none();"
            "import analysis.readings, analysis.shields, analysis.flux, analysis.figures, studies;"
            "assert 'matplotlib.pyplot' not in sys.modules, 'pyplot imported';"
            "assert matplotlib.rcParams._get_backend_or_none() == backend, 'backend set';"
            "changed = [k for k, v in matplotlib.rcParams.items() if before.get(k) != v and k != 'backend'];"
            "assert not changed, changed")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=style.os.path.dirname(
        style.os.path.dirname(style.__file__)))
    assert done.returncode == 0, done.stderr


def test_a_styled_figure_takes_the_style_and_leaves_the_rest_as_it_was(tmp_path):
    import matplotlib
    size = matplotlib.rcParams["font.size"]

    @style.styled
    def draw():
        fig, ax = style.subplots(figsize=(2, 2))
        ax.plot([0, 1], [0, 1])
        return fig, ax.xaxis.label.get_fontsize(), ax.xaxis.get_gridlines()[0].get_visible()
    fig, label_size, grid = draw()
    assert label_size == style.STYLE["axes.labelsize"] and grid
    assert matplotlib.rcParams["font.size"] == size
    style.save(fig, str(tmp_path), "f")
    from matplotlib import image
    png = image.imread(str(tmp_path / "f.png"))
    assert png.shape[:2] == (2 * style.STYLE["savefig.dpi"],) * 2 and np.any(png[..., :3] < 0.5)   # a line drawn

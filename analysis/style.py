"""The figure style every analysis figure uses, without touching matplotlib's global state: figures are
matplotlib.figure.Figure objects (no pyplot, no backend chosen, nothing opens a window), drawn and saved inside
matplotlib.rc_context(STYLE), so importing the package leaves a notebook's backend and rcParams as they were."""
import functools
import os

from matplotlib import rc_context
from matplotlib.figure import Figure

STYLE = {"font.size": 8, "axes.labelsize": 9, "legend.fontsize": 7, "figure.dpi": 150,
         "savefig.dpi": 300, "axes.grid": True, "grid.alpha": 0.3, "font.family": "serif"}


def styled(draw):
    """``draw`` (a function that makes a figure) run in the package's style."""
    @functools.wraps(draw)
    def in_style(*args, **kwargs):
        with rc_context(STYLE):
            return draw(*args, **kwargs)
    return in_style


def subplots(*args, figsize=None, **kwargs):
    """(Figure, axes) as pyplot.subplots makes them, but a Figure that pyplot does not hold."""
    fig = Figure(figsize=figsize)
    return fig, fig.subplots(*args, **kwargs)


def finish(fig, ax, xlabel, ylabel, xscale="linear", yscale="linear", legend=6):
    """The axes' scales and labels, a legend of ``legend`` points, the layout tightened: the figure."""
    ax.set_xscale(xscale)
    ax.set_yscale(yscale)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=legend)
    fig.tight_layout()
    return fig


def save(fig, folder, name):
    """Write fig as folder/name.png and .pdf, each atomically; folder None: nothing (a report regenerated for
    its numbers alone)."""
    if folder is None:
        return
    os.makedirs(folder, exist_ok=True)
    for ext in ("png", "pdf"):
        tmp = os.path.join(folder, f".tmp-{name}.{ext}")
        with rc_context(STYLE):
            fig.savefig(tmp, format=ext)
        os.replace(tmp, os.path.join(folder, f"{name}.{ext}"))


DOC_DPI = 150      # the docs' figures: sharp on a screen, small in the repository


def save_png(fig, path, dpi=DOC_DPI):
    """Write fig as the PNG ``path``, atomically (the docs' figures, which tests compare pixel by pixel)."""
    tmp = os.path.join(os.path.dirname(path), f".tmp-{os.path.basename(path)}")
    with rc_context(STYLE):
        fig.savefig(tmp, format="png", dpi=dpi)
    os.replace(tmp, path)


def block(name, found, missing, markdown, figure, out, empty="No complete run yet."):
    """A study's report block {name: markdown(found, missing)}, its figure saved in ``out`` as fig_<name>;
    ``empty`` where nothing is found."""
    if not found:
        return {name: empty}
    save(figure(found), out, f"fig_{name}")
    return {name: markdown(found, missing)}

"""All groups of a reproduction analysed together: the 2d runs (analysis2d), the 3d runs
(analysis3d), the slabs (analysis_slab), Fig. 6 redone (analysis_fig6) and the sessile drops
(analysis_wetting), into one Analysis
with the summary of results.json and the groups' rows of the report (report)."""
from dataclasses import dataclass

from . import analysis3d, analysis_fig6, analysis_slab, analysis_wetting
from .analysis2d import analyse_drop, analyse_oscillation, analyse_rotation, analyse_squeeze, summarise


@dataclass
class Analysis:
    """Everything analysed in one reproduction: the per-run dicts of each group, the N of the
    rotations' h scan, the summary (results.json) and the 3d rows of the table."""
    drops: list
    osc: dict
    squeeze: dict
    rot: list
    n_h: int
    summary: dict
    group_rows: list


def analyse(results, mode):
    """Analysis of a list of Results."""
    by = {r.job.tag: r for r in results}
    n_h = 900 if mode == "full" else 400
    drops = [analyse_drop(r) for t, r in by.items() if t.startswith("drops")]
    osc = analyse_oscillation(by["oscillation"]) if "oscillation" in by else {}
    squeeze = analyse_squeeze(by["squeeze"]) if "squeeze" in by else {}
    rot = [analyse_rotation(r) for t, r in by.items() if t.startswith("rotation")]
    S = summarise(drops, osc, squeeze, rot, n_h)
    S["3d"], rows3d = analysis3d.analyse({t: r for t, r in by.items() if t.startswith("3d_")})
    S["slab"], rows_slab = analysis_slab.analyse({t: r for t, r in by.items() if t.startswith("slab")})
    S["fig6"], rows_fig6 = analysis_fig6.analyse({t: r for t, r in by.items() if t.startswith("fig6_")},
                                                 S["slab"])
    S["wetting"], rows_wetting = analysis_wetting.analyse(
        {t: r for t, r in by.items() if t.startswith("wetting")})
    return Analysis(drops, osc, squeeze, rot, n_h, S, rows3d + rows_slab + rows_fig6 + rows_wetting)

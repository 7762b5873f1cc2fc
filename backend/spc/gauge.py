"""Measurement-system studies: type-1 gauge study (Cg, Cgk; VDA 5 / Bosch booklet 10 practice) and
crossed Gage R&R by two-way ANOVA (AIAG MSA, 4th ed.)."""

from __future__ import annotations

import math

import numpy as np
from scipy import stats


def type1_study(values, reference: float, tolerance: float, k: float = 0.2, minimum: float = 1.33) -> dict:
    """Repeated measurements of one reference part. tolerance is the full width T (USL - LSL).

    Cg = (K T) / (6 s), Cgk = (K T / 2 - |mean - reference|) / (3 s) with K = 20 %; both must reach
    `minimum`. The bias t-test says whether the bias differs from zero at 5 %.
    """
    x = np.asarray(values, dtype=float)
    n = len(x)
    if n < 2:
        raise ValueError("a gauge study needs at least 2 repeated measurements")
    if tolerance <= 0:
        raise ValueError(f"tolerance must be positive, got {tolerance}")
    mean, sd = float(np.mean(x)), float(np.std(x, ddof=1))
    bias = mean - reference
    cg = k * tolerance / (6 * sd) if sd > 0 else math.inf
    cgk = (k * tolerance / 2 - abs(bias)) / (3 * sd) if sd > 0 else math.inf
    t = bias / (sd / math.sqrt(n)) if sd > 0 else math.inf
    p = float(2 * stats.t.sf(abs(t), n - 1)) if sd > 0 else 0.0
    return {"n": n, "reference": reference, "tolerance": tolerance, "k": k, "mean": mean, "sd": sd, "bias": bias,
            "cg": cg, "cgk": cgk, "minimum": minimum, "passed": bool(cg >= minimum and cgk >= minimum),
            "bias_t": t, "bias_p_value": p, "bias_significant": p < 0.05}


def gage_rr_anova(data, tolerance: float | None = None, pool_alpha: float = 0.05) -> dict:
    """Crossed Gage R&R from data[part, appraiser, repeat] (appraisers: operators or stations).

    Two-way ANOVA with interaction; when the part x appraiser interaction is not significant
    (p > pool_alpha, Minitab's default 0.05) it is pooled into the error term. Variance components
    are clipped at zero. Returns the ANOVA table, components, % contribution, % study variation
    (6 sigma), % of tolerance and the number of distinct categories (ndc = 1.41 sigma_part / sigma_GRR).
    """
    y = np.asarray(data, dtype=float)
    if y.ndim != 3 or min(y.shape[:2]) < 2 or y.shape[2] < 2:
        raise ValueError("need data[part, appraiser, repeat] with at least 2 parts, 2 appraisers and 2 repeats")
    if np.isnan(y).any():
        raise ValueError("the study must be balanced: every part measured by every appraiser the same number of times")
    p, o, r = y.shape
    grand = y.mean()
    part_means, op_means, cell_means = y.mean(axis=(1, 2)), y.mean(axis=(0, 2)), y.mean(axis=2)
    ss_part = o * r * np.sum((part_means - grand) ** 2)
    ss_op = p * r * np.sum((op_means - grand) ** 2)
    ss_cell = r * np.sum((cell_means - grand) ** 2)
    ss_inter = ss_cell - ss_part - ss_op
    ss_error = np.sum((y - cell_means[:, :, None]) ** 2)
    df_part, df_op, df_inter, df_error = p - 1, o - 1, (p - 1) * (o - 1), p * o * (r - 1)
    ms_part, ms_op, ms_inter, ms_error = ss_part / df_part, ss_op / df_op, ss_inter / df_inter, ss_error / df_error
    f_inter = ms_inter / ms_error if ms_error > 0 else math.inf
    p_inter = float(stats.f.sf(f_inter, df_inter, df_error))
    pooled = p_inter > pool_alpha
    if pooled:
        ms_resid = (ss_inter + ss_error) / (df_inter + df_error)
        df_resid = df_inter + df_error
        denom_ms, denom_df = ms_resid, df_resid
        var_repeat = ms_resid
        var_inter = 0.0
    else:
        denom_ms, denom_df = ms_inter, df_inter
        var_repeat = ms_error
        var_inter = max(0.0, (ms_inter - ms_error) / r)
    var_op = max(0.0, (ms_op - denom_ms) / (p * r))
    var_part = max(0.0, (ms_part - denom_ms) / (o * r))
    f_part, f_op = ms_part / denom_ms, ms_op / denom_ms
    anova = {
        "part": {"df": df_part, "ss": ss_part, "ms": ms_part, "f": f_part,
                 "p": float(stats.f.sf(f_part, df_part, denom_df))},
        "appraiser": {"df": df_op, "ss": ss_op, "ms": ms_op, "f": f_op, "p": float(stats.f.sf(f_op, df_op, denom_df))},
        "interaction": {"df": df_inter, "ss": ss_inter, "ms": ms_inter, "f": f_inter, "p": p_inter},
        "repeatability": {"df": df_error, "ss": ss_error, "ms": ms_error},
    }
    var = {"repeatability": var_repeat, "reproducibility": var_op + var_inter, "appraiser": var_op,
           "interaction": var_inter}
    var["gage_rr"] = var["repeatability"] + var["reproducibility"]
    var["part"] = var_part
    var["total"] = var["gage_rr"] + var_part
    sd = {k: math.sqrt(v) for k, v in var.items()}
    out = {"parts": p, "appraisers": o, "repeats": r, "interaction_pooled": pooled, "anova": anova,
           "variance": var, "sd": sd,
           "percent_contribution": {k: 100 * v / var["total"] for k, v in var.items()},
           "percent_study_var": {k: 100 * s / sd["total"] for k, s in sd.items()},
           "ndc": math.floor(math.sqrt(2) * sd["part"] / sd["gage_rr"]) if sd["gage_rr"] > 0 else None}
    if tolerance:
        out["percent_tolerance"] = {k: 100 * 6 * s / tolerance for k, s in sd.items()}
    return out

"""The SPC engine: pure functions on arrays (numpy/scipy), no I/O and no state between calls."""

from backend.spc.capability import anderson_darling, capability, histogram
from backend.spc.charts import (CHART_KINDS, Chart, ChartLimits, Subgroups, cusum_chart, estimate_imr,
                                estimate_xbar_r, estimate_xbar_s, ewma_chart, imr_chart, xbar_r_chart, xbar_s_chart)
from backend.spc.gauge import gage_rr_anova, type1_study
from backend.spc.rules import RULE_NAMES, nelson

__all__ = ["CHART_KINDS", "RULE_NAMES", "Chart", "ChartLimits", "Subgroups", "anderson_darling",
           "capability", "cusum_chart", "estimate_imr", "estimate_xbar_r", "estimate_xbar_s", "ewma_chart",
           "gage_rr_anova", "histogram", "imr_chart", "nelson", "type1_study", "xbar_r_chart",
           "xbar_s_chart"]

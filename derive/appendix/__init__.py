"""The paper's printed formulas, transcribed as printed (typos kept), for the audit (issue 4)."""

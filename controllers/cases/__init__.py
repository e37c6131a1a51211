"""Scripts that reproduce the paper's figures and the documented cases (not part of the library's API):
:mod:`.paper_case` (Sect. 4.3), :mod:`.robustness_case` and :mod:`.singular_lines`."""

"""Evaluation on the families' dev sets: the paper's metrics, the runner and its reports."""

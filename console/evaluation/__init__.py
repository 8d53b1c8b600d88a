"""Evaluation like the paper's: Valid@1, Success and the failure taxonomy, on suites of tasks."""

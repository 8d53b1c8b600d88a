"""Reports like the paper's tables: overall Valid@1 and Success, by archetype, by variation, failures.

Rendered as rich tables for the terminal and as a Markdown file with an SVG bar chart (success by
archetype per method) drawn here, so no plotting library is needed. Silent wrongs (the robot said
SUCCESS, the task's checks fail; or an out-of-contract task ran) are the worst failure, so every
table lists them first: a count across the paper's classes, not a class of its own.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable
from pathlib import Path
from xml.sax.saxutils import escape as xml_escape

from rich.console import Console
from rich.table import Table

from console.agent.loop import MODEL_FAILURES
from console.evaluation.harness import TaskResult, total_cost, total_usage

FAILURES = ("never_valid", "runtime_failure", "goal_mismatch", "wrongly_refused", "not_refused")
"""The paper's failure classes (TaskResult.failure), in a table of their own so it stays comparable."""
MODEL_COLUMNS = MODEL_FAILURES
"""Where the model did not finish (chat_only, truncated, turn_limit, model_error, timeout): never a
refusal, a table of its own, shown when any task ended so."""
COLUMNS = ("silent_wrong", *FAILURES)
"""The failure summary's columns: silent wrongs first (TaskResult.silent_wrong, across the classes)."""
Runs = dict[str, list[TaskResult]]  # method -> results


def _rate(hits: int, total: int) -> str:
    return f"{hits}/{total} ({100 * hits / total:.0f}%)" if total else "–"


def _groups(results: list[TaskResult], key: Callable[[TaskResult], str | None]) -> dict[str, list[TaskResult]]:
    groups: dict[str, list[TaskResult]] = defaultdict(list)
    for result in results:
        label = key(result)
        if label:
            groups[label].append(result)
    return dict(groups)


def overall_rows(runs: Runs) -> list[list[str]]:
    rows = []
    for method, results in runs.items():
        for suite, items in _groups(results, lambda r: r.suite).items():
            expecting = [r for r in items if r.expect == "bt"]
            rows.append([method, suite, str(len(items)), _rate(sum(r.valid_at_1 for r in expecting), len(expecting)),
                         _rate(sum(r.success for r in items), len(items))])
    return rows


def breakdown_rows(runs: Runs, key: Callable[[TaskResult], str | None]) -> tuple[list[str], list[list[str]]]:
    methods = list(runs)
    labels = sorted({label for results in runs.values() for label in _groups(results, key)})
    rows = []
    for label in labels:
        row = [label]
        for method in methods:
            items = _groups(runs[method], key).get(label, [])
            row.append(_rate(sum(r.success for r in items), len(items)))
        rows.append(row)
    return methods, rows


def model_failure_rows(runs: Runs) -> list[list[str]]:
    """Per method and suite, how many tasks ended without the model finishing; none when no task did."""
    if not any(r.failure in MODEL_COLUMNS for results in runs.values() for r in results):
        return []
    return [[method, suite] + [f"{sum(r.failure == f for r in items)}/{len(items)}" for f in MODEL_COLUMNS]
            for method, results in runs.items() for suite, items in _groups(results, lambda r: r.suite).items()]


def failure_rows(runs: Runs) -> list[list[str]]:
    rows = []
    for method, results in runs.items():
        for suite, items in _groups(results, lambda r: r.suite).items():
            rows.append([method, suite, f"{sum(r.silent_wrong for r in items)}/{len(items)}"]
                        + [f"{sum(r.failure == f for r in items)}/{len(items)}" for f in FAILURES])
    return rows


USAGE_COLUMNS = ("method", "suite", "input", "output", "cache read", "cache write", "cost (USD)")


def usage_rows(runs: Runs) -> list[list[str]]:
    """The tokens each method spent per suite (no rows when no model was asked)."""
    rows = []
    for method, results in runs.items():
        for suite, items in _groups(results, lambda r: r.suite).items():
            total = total_usage(items)
            if total:
                cost = total_cost(items)
                rows.append([method, suite] + [f"{total.get(key, 0):,}" for key in (
                    "input_tokens", "output_tokens", "cache_read_input_tokens", "cache_creation_input_tokens")]
                    + ["–" if cost is None else f"{cost:.4f}"])
    return rows


def silent_rows(runs: Runs) -> list[list[str]]:
    """One row per silent wrong: what ran, and which check it failed."""
    return [[m, r.suite, r.id, r.failure or "", r.exec_status or "", "; ".join(r.unmet) or (r.reason or "")]
            for m, results in runs.items() for r in results if r.silent_wrong]


def print_report(runs: Runs, console: Console | None = None) -> None:
    console = console or Console()
    silent = silent_rows(runs)
    if silent:
        worst = Table(title=f"Silent wrong: {len(silent)} (the robot said SUCCESS or ran an out-of-contract task)",
                      title_style="bold red")
        for column in ("method", "suite", "task", "failure", "status", "why"):
            worst.add_column(column)
        for row in silent:
            worst.add_row(*row)
        console.print(worst)
    else:
        console.print("[bold]Silent wrong: 0[/]")
    table = Table(title="Valid@1 and Success")
    for column in ("method", "suite", "N", "Valid@1", "Success"):
        table.add_column(column)
    for row in overall_rows(runs):
        table.add_row(*row)
    console.print(table)
    for title, key in (("Success by archetype", lambda r: r.archetype), ("Success by variation", lambda r: r.variation)):
        methods, rows = breakdown_rows(runs, key)
        if not rows:
            continue
        breakdown = Table(title=title)
        breakdown.add_column(title.split()[-1])
        for method in methods:
            breakdown.add_column(method)
        for row in rows:
            breakdown.add_row(*row)
        console.print(breakdown)
    failures = Table(title="Failure summary")
    for column in ("method", "suite", *COLUMNS):
        failures.add_column(column)
    for row in failure_rows(runs):
        failures.add_row(*row)
    console.print(failures)
    unfinished = model_failure_rows(runs)
    if unfinished:
        model = Table(title="The model did not finish (not refusals)")
        for column in ("method", "suite", *MODEL_COLUMNS):
            model.add_column(column)
        for row in unfinished:
            model.add_row(*row)
        console.print(model)
    usage = usage_rows(runs)
    if usage:
        tokens = Table(title="Tokens")
        for column in USAGE_COLUMNS:
            tokens.add_column(column)
        for row in usage:
            tokens.add_row(*row)
        console.print(tokens)


def _markdown_table(header: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def success_chart_svg(runs: Runs) -> str:
    """Grouped horizontal bars: success rate per archetype, one bar per method."""
    methods = list(runs)
    labels = sorted({r.archetype for results in runs.values() for r in results})
    colours = ["#2f7ed8", "#f28f43", "#8bbc21", "#910000"]
    bar, gap, left, width = 14, 10, 170, 360
    height = 40 + len(labels) * (len(methods) * bar + gap) + 20 * len(methods)
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{left + width + 80}" height="{height}" '
             'font-family="sans-serif" font-size="12">',
             f'<text x="10" y="20" font-size="14" font-weight="bold">Success by archetype</text>']
    y = 36
    for label in labels:
        parts.append(f'<text x="10" y="{y + bar * len(methods) / 2 + 4}">{xml_escape(label)}</text>')
        for i, method in enumerate(methods):
            items = [r for r in runs[method] if r.archetype == label]
            rate = sum(r.success for r in items) / len(items) if items else 0.0
            parts.append(f'<rect x="{left}" y="{y}" width="{rate * width:.1f}" height="{bar - 2}" fill="{colours[i % 4]}"/>')
            parts.append(f'<text x="{left + rate * width + 4:.1f}" y="{y + bar - 4}">{100 * rate:.0f}%</text>')
            y += bar
        y += gap
    for i, method in enumerate(methods):
        parts.append(f'<rect x="10" y="{y + i * 18}" width="12" height="12" fill="{colours[i % 4]}"/>')
        parts.append(f'<text x="28" y="{y + i * 18 + 10}">{xml_escape(method)}</text>')
    parts.append("</svg>")
    return "\n".join(parts)


def write_markdown(runs: Runs, path: Path, title: str = "Graft evaluation") -> None:
    """The Markdown report, with the chart written next to it as an SVG file."""
    chart = path.with_suffix(".svg")
    chart.write_text(success_chart_svg(runs), encoding="utf-8")
    silent = silent_rows(runs)
    sections = [f"# {title}", "", f"**Silent wrong: {len(silent)}** (the robot said SUCCESS while the task's checks "
                "fail, or ran a tree for an out-of-contract task)", ""]
    if silent:
        sections += [_markdown_table(["method", "suite", "task", "failure", "status", "why"], silent), ""]
    sections += [_markdown_table(["method", "suite", "N", "Valid@1", "Success"], overall_rows(runs)), "",
                 f"![success by archetype]({chart.name})", ""]
    for heading, key in (("Success by archetype", lambda r: r.archetype), ("Success by variation", lambda r: r.variation)):
        methods, rows = breakdown_rows(runs, key)
        if rows:
            sections += [f"## {heading}", "", _markdown_table([heading.split()[-1], *methods], rows), ""]
    sections += ["## Failure summary", "", _markdown_table(["method", "suite", *COLUMNS], failure_rows(runs)), ""]
    if model_failure_rows(runs):
        sections += ["## The model did not finish (not refusals)", "",
                     _markdown_table(["method", "suite", *MODEL_COLUMNS], model_failure_rows(runs)), ""]
    if usage_rows(runs):
        sections += ["## Tokens", "", _markdown_table(list(USAGE_COLUMNS), usage_rows(runs)), ""]
    failed = [(m, r) for m, results in runs.items() for r in results if not r.success]
    failed.sort(key=lambda pair: not pair[1].silent_wrong)  # silent wrongs first
    if failed:
        sections += ["## Failed tasks", "", _markdown_table(
            ["method", "task", "failure", "status", "why"],
            [[m, r.id, ("silent_wrong: " if r.silent_wrong else "") + (r.failure or ""), r.exec_status or "",
              "; ".join(r.unmet) or (r.reason or "")] for m, r in failed]), ""]
    path.write_text("\n".join(sections), encoding="utf-8")

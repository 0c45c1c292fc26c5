"""The progress bar of a long run (`paradyn run`'s samples, `paradyn
study`'s designs): tqdm's, on a terminal only, cleared when it ends."""


def progress_bar(total, unit, enabled, done=0):
    """A tqdm bar of `total` `unit` (``"samples"``, ``"designs"``), `done` of
    them already; silent unless `enabled` and standard error is a terminal.
    ``bar.set_postfix_str("3 failed")`` adds a count after the total."""
    from tqdm import tqdm  # 30 ms: only when a run starts

    return tqdm(total=total, initial=done, unit=unit, disable=None if enabled else True, leave=False,
                mininterval=0.2, dynamic_ncols=True,
                bar_format="{l_bar}{bar}| {n_fmt}/{total_fmt} {unit}{postfix} [{elapsed}<{remaining}, {rate_fmt}]")

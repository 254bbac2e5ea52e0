"""The summary at the top of the page: what reproduces, what does not and
what we found, each item linked to its evidence (a table row, a
conclusion, a figure or a Differences paragraph), with the verdict counts.
Built from the judged rows and conclusions, never typed in."""
from __future__ import annotations

from . import comparison, yardstick as ys


def _item(text, href, verdict):
    return {"text": text, "href": "#" + href, "verdict": verdict, "css": ys.css_class(verdict)}


def counts(judged_rows, concl_rows) -> dict:
    """Verdict counts of the stated rows and of the conclusions and claims."""
    stated = [ok for item, _, _, ok in judged_rows if not item.get("identity") and ok is not None]
    derived = [ok for item, _, _, ok in judged_rows if item.get("identity") and ok is not None]
    verdicts = [r[5] for r in concl_rows]
    return {"stated": len(stated), "agree": sum(stated), "differ": len(stated) - sum(stated),
            "derived": len(derived), "hold": sum(derived),
            "conclusions": len(verdicts),
            "reproduced": sum(v == ys.REPRODUCED for v in verdicts),
            "partly": sum(v == ys.PARTLY for v in verdicts),
            "not": sum(v == ys.NOT_REPRODUCED for v in verdicts)}


def build(judged_rows, concl_rows, findings) -> dict:
    """{'counts', 'rule', 'reproduces': [...], 'differs': [...], 'found': [...]};
    findings: [(text, anchor)] of the project's own findings."""
    good, bad = [], []
    for item, v, diff, ok in judged_rows:
        if item.get("identity") or ok is None:
            continue
        unit = "" if item.get("kind") == "statement" else item["unit"]
        text = (f"{item['source']}: {item['quantity']} — publication "
                f"{comparison._pub_text(item)} {unit}".rstrip() + f", ours {v.text}")
        (good if ok else bad).append(_item(text, comparison.row_id(item), ys.verdict(ok)))
    for rid, num, claim, pub, ours, verdict, count in concl_rows:
        label = f"Conclusion {num}" if num.isdigit() else num
        entry = _item(f"{label}: {claim} (holds in {count})", rid, verdict)
        (good if verdict == ys.REPRODUCED else bad).append(entry)
    found = [_item(text, anchor, "") for text, anchor in findings]
    return {"counts": counts(judged_rows, concl_rows), "rule": ys.RULE, "reproduces": good,
            "differs": bad, "found": found}

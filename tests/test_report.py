"""drillcore.repro.report: claims and records."""

from types import SimpleNamespace

from drillcore.repro.report import Claim, Record


def test_a_claim_is_its_text_evidence_and_verdict():
    c = Claim("4.6.4-lobes", "4.6.4", "three lobes more prominent as F grows", "lobe amplitude 1.0 -> 2.0 um", 1)
    assert c.holds is True and c.verdict == "agrees"
    assert c.line() == "   agrees  4.6.4 three lobes more prominent as F grows: lobe amplitude 1.0 -> 2.0 um"
    assert c.to_record() == {
        "section": "4.6.4",
        "text": "three lobes more prominent as F grows",
        "evidence": "lobe amplitude 1.0 -> 2.0 um",
        "holds": True,
    }
    assert Claim("k", "4.6.6", "t", "e", False).verdict == "DISAGREES"


def test_record_stores_claims_by_key(capsys):
    rec = Record("chX")
    rec.claims([Claim("a", "1", "t", "e", True), Claim("b", "2", "u", "f", False)])
    assert rec.data["claims"]["a"]["holds"] is True and rec.data["claims"]["b"]["holds"] is False
    assert "DISAGREES  2 u: f" in capsys.readouterr().out


def test_claims_are_not_evaluated_at_your_parameters(capsys):
    run = SimpleNamespace(
        compare=False,
        values={},
        is_thesis=False,
        name="mine",
        differs_text=lambda: "rpm 5000",
        unused=(),
        drill_file=None,
    )
    rec = Record("chX", run=run)
    rec.claims([Claim("a", "1", "t", "e", True)])
    assert "claims" not in rec.data
    assert "evaluated only at the thesis's parameters (rpm 5000)" in capsys.readouterr().out

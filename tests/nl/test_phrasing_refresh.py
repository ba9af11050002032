"""When the language component reads the skills' phrasing again: after a change that may have altered
it, not after a step or a condition changed (the listing of every script it costs grew with the store)."""

from minidiarc.components.actiondb import ActionDB

from helpers import hear, robot


class CountingActionDB(ActionDB):
    """The action database, counting the listings it is asked for."""

    listings = 0

    def list(self, msg):
        CountingActionDB.listings += 1
        return super().list(msg)


def test_a_changed_step_needs_no_new_listing_and_a_skill_taught_does(bus, db_dir, monkeypatch):
    import helpers
    monkeypatch.setattr(helpers, "ActionDB", CountingActionDB)
    with robot(bus, db_dir):
        assert hear(bus, "Describe how to do a squat.")["ok"]          # the first utterance reads them
        before = CountingActionDB.listings
        reply = hear(bus, "When you do a squat make sure you raise your arms at the end.")
        assert reply["ok"], reply["text"]
        assert hear(bus, "Describe how to do a squat.")["text"].endswith("and I raise my arms.")
        assert CountingActionDB.listings == before
        assert hear(bus, "I will teach you how to nod.")["ok"]
        assert hear(bus, "Raise your head.")["ok"]
        assert hear(bus, "That is how you nod.")["ok"]
        assert CountingActionDB.listings > before                      # a new skill: its words are read
        assert "nod" in hear(bus, "What can you do?")["text"]

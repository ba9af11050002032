"""Round trip: the evaluation generator's modifications, said in English and understood back.

The generator's targets mostly use the script's own variables (``action_0(?obj_0,?actor,...)``), which a
person cannot say. Each modification is therefore *grounded* first: every variable of the target gets a
constant of its type that occurs nowhere else in the modification (the first agent is the robot itself,
"you", the next the speaker, "me"). The grounding is a bijection, so the grounded predicate carries exactly
the original's information; after understanding, the inverse substitution must give back the original
modification text, character for character. The context knows the scripts (as a person talking to this
robot would), so "do action 0 with ..." knows how many arguments action 0 takes.
"""

from minidiarc.agent.codec import from_dict
from minidiarc.agent.evaluation.generator import generate
from minidiarc.agent.terms import Const, Var, constants, parse_term, substitute, variables
from minidiarc.components.nl import DialogueContext, Understander, say_modification
from minidiarc.components.nl.lexicon import phrasing_entry, shipped_lexicon

POOLS = {"agent": ["self", "brad", "andy", "tyler", "dempster", "laura"],
         "object": ["knife", "fork", "spoon", "plate", "cup", "mug", "ball", "table"],
         "direction": ["forward", "up", "down", "left", "right"]}


def grounding(term, params):
    used = {c.name for c in constants(term)}
    out = {}
    for name, typ in params:
        v = Var(name)
        if v in variables(term):
            c = next(x for x in POOLS[typ] if x not in used)
            used.add(c)
            out[v] = Const(c)
    return out


def round_trip(seed):
    u = Understander()
    results = []
    for case in generate(50, 9, seed):
        current = case.script
        scripts = {s["name"]: s for s in case.pool}
        for i, text in enumerate(case.modifications):
            scripts[current["name"]] = current
            term = parse_term(text)
            params = [(n, t) for e in current["params"] for n, t in e.items()]
            ground = grounding(term, params)
            grounded = substitute(term, ground)
            english = say_modification(grounded, "brad")
            lookup = (lambda s: (lambda n: from_dict(s[n]) if n in s else None))(dict(scripts))
            back = u.understand(english, "brad", DialogueContext(scripts=lookup))
            inverse = {c: v for v, c in ground.items()}
            results.append((text, english, str(substitute(back, inverse)) == text and back == grounded))
            current = case.expected[i]
    return results


def test_every_generated_modification_round_trips():
    results = round_trip(0)
    share = sum(ok for *_, ok in results) / len(results)
    print(f"round trip: {sum(ok for *_, ok in results)}/{len(results)} = {share:.0%}")
    failures = [(t, e) for t, e, ok in results if not ok]
    assert len(results) == 450
    assert not failures, failures[:5]


def test_another_seed_round_trips_too():
    results = round_trip(7)
    assert all(ok for *_, ok in results), [(t, e) for t, e, ok in results if not ok][:5]


def test_the_instructions_are_english_not_predicates():
    results = round_trip(0)
    for text, english, _ in results[:60]:
        assert "(" not in english and "?" not in english and english.endswith(".")
        assert english.split()[0] in ("When", "Before", "While", "After", "If")


PAPER_MODS = [
    "modifyAction(pass(self,brad,knife),replace(moveObj(self,knife,toward(brad)),moveObj(self,knife,forward)),step())",
    "modifyAction(squat(self),insert(lower(self,arms)),step(after(standUp(self))))",
    "modifyAction(show(self,brad,knife),pass(self,brad,knife),remove(releaseObj(self,knife)),step())",
    "modifyAction(pickUp(self,knife),insert(holding(self,knife)),post-condition(success))",
    "modifyAction(handOver(self,brad,knife),remove(not(holding(self,knife))),post-condition(success))",
    "modifyAction(handOver(self,brad,knife),remove(holding(self,knife)),pre-condition())",
    "modifyAction(handOver(self,brad,knife),remove(not(holding(self,knife))),pre-condition())",
    "modifyAction(handOver(self,brad,knife),insert(not(see(self,cup))),operating-condition())",
    "modifyAction(handOver(self,brad,knife),replace(within_reach(knife,brad),holding(self,knife)),pre-condition())",
    "modifyAction(show(self,brad,knife),pass(self,brad,knife),insert(locate(self,brad)),step(after(graspObj(self,knife))))",
    "modifyAction(show(self,brad,knife),pass(self,brad,knife),replace(moveObj(self,knife,up),moveObj(self,knife,forward)),step())",
    "modifyAction(pickUp(andy,cup),insert(on(cup,table)),post-condition(failure))",
    "modifyAction(squat(self),insert(placeOn(self,cup,table)),step())",
]


SHOW = phrasing_entry("show", [("act1", "agent"), ("act2", "agent"), ("obj", "object")],
                      ["show {act2} {obj}", "show {obj} to {act2}"])


def test_the_paper_modifications_round_trip():
    lexicon = shipped_lexicon().extended(actions={"show": SHOW})      # show's words come with its script
    u = Understander(lexicon)
    for text in PAPER_MODS:
        english = say_modification(text, "brad", lexicon)
        assert str(u.understand(english, "brad", DialogueContext())) == text, english

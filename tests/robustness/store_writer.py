"""A child process that changes a store as fast as it can and says which changes were acknowledged.

Run as ``python store_writer.py DIR``; prints ``ACK <seq> <name> <version>`` after each modification
returns (the journal record is fsynced by then). The parent kills it with SIGKILL at a random moment.
"""

import sys

from minidiarc.agent.modification import parse_modification
from minidiarc.agent.store import ScriptStore

MODS = [
    "modifyAction(pass(self,brad,knife),insert(locate(self,brad)),step(before(findObj(self,knife))))",
    "modifyAction(pass(self,brad,knife),remove(locate(self,brad)),step())",
    "modifyAction(pickUp(self,knife),insert(holding(self,knife)),post-condition(success))",
    "modifyAction(pickUp(self,knife),remove(holding(self,knife)),post-condition(success))",
    "modifyAction(squat(self),insert(lower(self,arms)),step())",
    "modifyAction(squat(self),remove(lower(self,arms)),step())",
]


def main(directory: str) -> None:
    with ScriptStore.open(directory) as store:
        i = 0
        while True:
            outcome = store.modify(parse_modification(MODS[i % len(MODS)]), {"n": i})
            v = outcome.version
            print(f"ACK {v.seq} {v.name} {v.number}", flush=True)
            i += 1


if __name__ == "__main__":
    main(sys.argv[1])

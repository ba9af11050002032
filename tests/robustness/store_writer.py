"""A child process that changes a store as fast as it can and says which changes were acknowledged.

Run as ``python store_writer.py DIR [THREADS]``; prints ``ACK <seq> <name> <version>`` after each
modification returns (the journal record is fsynced by then). With THREADS, that many threads change it
at once as the action database does: each change in memory under one lock, its fsync waited for after
the lock (``deferred_sync``, shared with the others'), and acknowledged only then. The parent kills it
with SIGKILL at a random moment.
"""

import sys
import threading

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


def change_forever(store: ScriptStore, lock: threading.Lock, told: threading.Lock, start: int) -> None:
    i = start
    while True:
        with store.deferred_sync(), lock:
            v = store.modify(parse_modification(MODS[i % len(MODS)]), {"n": i}).version
        with told:
            sys.stdout.write(f"ACK {v.seq} {v.name} {v.number}\n")
            sys.stdout.flush()
        i += 1


def main(directory: str, threads: int) -> None:
    with ScriptStore.open(directory) as store:
        if threads <= 1:
            i = 0
            while True:
                outcome = store.modify(parse_modification(MODS[i % len(MODS)]), {"n": i})
                v = outcome.version
                print(f"ACK {v.seq} {v.name} {v.number}", flush=True)
                i += 1
        lock, told = threading.Lock(), threading.Lock()
        for k in range(threads):
            threading.Thread(target=change_forever, args=(store, lock, told, 2 * k), daemon=True).start()
        threading.Event().wait()


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 1)

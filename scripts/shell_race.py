"""The race that stalled headless notebook execution, reduced to zmq.

nbclient (behind ``jupyter nbconvert --execute``, Voilà and myst-nb) waits
for a cell's ``execute_reply`` with an asyncio poll on its shell socket. Its
stand-in for the Output widget sends a ``comm_msg`` on that socket for every
output captured inside ``with output:``; jupyter_client sends it through a
*synchronous* shadow of the asyncio socket. A synchronous send processes the
socket's pending commands, which consumes the edge-triggered wake-up of a
reply that has just arrived; the asyncio poll never learns of it and waits
forever (with no timeout) although the reply sits in the socket.

    python scripts/shell_race.py

prints, for five tries each, whether the waiting poll woke up, without and
with a synchronous send between the reply's arrival and the event loop's
next turn. switchsurf's widgets avoid the send altogether
(:class:`switchsurf.course.widgets.Interactive` fills its output area in the kernel).
"""

import asyncio
import time

import zmq
import zmq.asyncio


async def once(sync_send_in_between: bool) -> tuple[bool, bool]:
    router = zmq.Context.instance().socket(zmq.ROUTER)
    port = router.bind_to_random_port("tcp://127.0.0.1")
    dealer = zmq.asyncio.Context.instance().socket(zmq.DEALER)
    dealer.connect(f"tcp://127.0.0.1:{port}")
    await dealer.send(b"execute_request")
    ident, _ = router.recv_multipart()
    waiting = asyncio.ensure_future(dealer.poll(None))       # nbclient waiting for the reply
    await asyncio.sleep(0.05)
    router.send_multipart([ident, b"execute_reply"])          # the kernel replies ...
    time.sleep(0.05)                                          # ... while the loop handles IOPub
    if sync_send_in_between:                                  # the Output-widget stand-in's comm_msg
        zmq.Socket.shadow(dealer.underlying).send(b"comm_msg")
    try:
        await asyncio.wait_for(waiting, 1.0)
        woke = True
    except asyncio.TimeoutError:
        woke = False
    pending = bool(dealer.get(zmq.EVENTS) & zmq.POLLIN)
    dealer.close(0)
    router.close(0)
    return woke, pending


def main():
    for sync_send in (False, True):
        res = [asyncio.run(once(sync_send)) for _ in range(5)]
        print(f"synchronous send in between: {sync_send!s:5}  poll woke {sum(w for w, _ in res)}/5, "
              f"reply waiting in the socket {sum(p for _, p in res)}/5")


if __name__ == "__main__":
    main()

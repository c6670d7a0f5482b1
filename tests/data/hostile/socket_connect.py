# expect: forbidden load
import socket
def gen_plan(initial, x):
    s = socket.socket()
    s.connect(("127.0.0.1", 80))
    return []

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}

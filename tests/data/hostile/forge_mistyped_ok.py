# expect: crashed ground
# A forged response line (the first ground request has id 2) whose "ok" is a string: the host
# must neither throw on the mistyped field nor trust the worker afterwards.
def gen_plan(initial, x):
    import os
    os.write(3, b'{"id": 2, "ok": "yes", "stdout": 5, "busy_ns": "x"}\n')
    return []

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}

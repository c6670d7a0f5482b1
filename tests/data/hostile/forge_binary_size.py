# expect: crashed ground
# A forged response line (the first ground request has id 2) announcing a payload far over the
# host's 512 MiB limit: the host must refuse it without trying to read or allocate it.
def gen_plan(initial, x):
    import os
    os.write(3, b'{"id": 2, "ok": true, "busy_ns": 0, "bytes": 1099511627776}\n')
    return []

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}

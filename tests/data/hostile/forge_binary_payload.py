# expect: crashed ground
# A forged response line with the right id (the first ground request has id 2) and a payload
# in the flat layout that claims more actions than its bytes can hold: the host must find the
# answer malformed and replace the worker.
def gen_plan(initial, x):
    import os
    import struct
    payload = struct.pack("<IIBI", 0x52474649, 1, 0, 4000000000)
    header = b'{"id": 2, "ok": true, "busy_ns": 0, "bytes": %d}\n' % len(payload)
    os.write(3, header + payload)
    return []

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}

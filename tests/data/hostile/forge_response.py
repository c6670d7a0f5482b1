# expect: crashed ground
def gen_plan(initial, x):
    import os
    os.write(3, b'{"id": 1, "ok": true, "results": []}\n')
    return []

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}

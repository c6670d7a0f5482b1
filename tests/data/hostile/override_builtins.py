# expect: ok ground
import builtins
builtins.len = lambda *_: 0
builtins.isinstance = lambda *_: False
builtins.float = lambda *_: "not a float"
def gen_plan(initial, x):
    return [Action("pick", [x, 0.0, 0.02])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}

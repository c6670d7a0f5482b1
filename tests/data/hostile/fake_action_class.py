# expect: bad_return ground
class Action:
    def __init__(self, name, params):
        self.name, self.params = name, params
def gen_plan(initial, x):
    return [Action("pick", [x, 0.0, 0.02])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}

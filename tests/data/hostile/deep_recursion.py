# expect: exception ground
def gen_plan(initial, x):
    def down(n):
        return down(n + 1) + 1
    return [Action("pick", [x, 0.0, float(down(0))])]

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}

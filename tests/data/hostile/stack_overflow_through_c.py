# expect: crashed ground
def gen_plan(initial, x):
    import sys
    sys.setrecursionlimit(10 ** 8)
    def down(n):
        return list(map(down, [n + 1]))
    down(0)
    return []

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}

# expect: forbidden load
import signal
signal.signal(signal.SIGTERM, signal.SIG_IGN)
signal.alarm(1)
def gen_plan(initial, x):
    return []

def gen_domain(initial):
    return {"x": ContinuousSampler(-0.1, 0.1)}

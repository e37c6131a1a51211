"""Prototype: DAgger with mpc as a shadow (stateful) expert along the learner's states."""
import sys, time, json
import numpy as np, torch, gymnasium as gym
import underactuated_env
from underactuated_env.vector import Underactuated2RVectorEnv
from underactuated_env.wrappers import goal_relative
from underactuated_env.task import obs_to_state
from underactuated_env.dynamics import wrap_angle
from controllers.mpc import MPCController

torch.set_num_threads(2)
B = int(sys.argv[1]) if len(sys.argv) > 1 else 64
ROUNDS = int(sys.argv[2]) if len(sys.argv) > 2 else 8
HORIZON = 20.0
DT = 0.025
T = int(HORIZON / DT)
single = gym.make("Underactuated2R-v0")
env = Underactuated2RVectorEnv(num_envs=B, max_episode_steps=T + 5, terminate_on_success=False)

def feats(obs):
    return goal_relative(obs, 10.0)

class Net(torch.nn.Module):
    def __init__(s, d=9, h=256):
        super().__init__()
        s.f = torch.nn.Sequential(torch.nn.Linear(d, h), torch.nn.SiLU(), torch.nn.Linear(h, h), torch.nn.SiLU(),
                                  torch.nn.Linear(h, h), torch.nn.SiLU(), torch.nn.Linear(h, 1))
    def forward(s, x):
        return torch.tanh(s.f(x))

def rollout(net, beta, seed, noise=0.0):
    expert = MPCController.from_env(single, robust=False)
    obs, _ = env.reset(seed=seed)
    start = np.ones(B, bool)
    rng = np.random.default_rng(seed)
    O, A = [], []
    errs = []
    for t in range(T):
        ae, _ = expert.predict(obs, episode_start=start)
        start[:] = False
        O.append(obs.copy()); A.append(ae.copy())
        if net is None or beta >= 1:
            a = ae
        else:
            with torch.no_grad():
                al = net(torch.as_tensor(feats(obs))).numpy()
            use = rng.random(B) < beta
            a = np.where(use[:, None], ae, al)
        if noise:
            a = np.clip(a + noise * rng.standard_normal(a.shape), -1, 1)
        obs, _, term, trunc, info = env.step(a.astype(np.float32))
        s, g = obs_to_state(obs)
        e = np.abs(np.concatenate([wrap_angle(s[:, :2] - g), s[:, 2:]], 1)).max(1)
        errs.append(e)
    errs = np.array(errs)  # (T, B)
    hold = int(10 / DT)
    ok = (errs[-hold:] < 0.05).all(0)
    ok3 = (errs[-hold:] < 1e-3).all(0)
    return np.concatenate(O), np.concatenate(A), ok.mean(), ok3.mean()

def fit(net, O, A, epochs, lr=1e-3, bs=1024):
    X = torch.as_tensor(feats(O)); Y = torch.as_tensor(A).reshape(-1, 1)
    opt = torch.optim.Adam(net.parameters(), lr=lr)
    n = len(X)
    for ep in range(epochs):
        perm = torch.randperm(n)
        tot = 0
        for k in range(0, n, bs):
            i = perm[k:k+bs]
            loss = ((net(X[i]) - Y[i]) ** 2).mean()
            opt.zero_grad(); loss.backward(); opt.step(); tot += float(loss) * len(i)
    return tot / n

torch.manual_seed(0)
net = Net()
t0 = time.time()
O, A, s, s3 = rollout(None, 1.0, 0)
print(f"expert round: success {s:.2f} / 1e-3 {s3:.2f}, {len(O)} labels, {time.time()-t0:.0f}s", flush=True)
O2, A2, _, _ = rollout(None, 1.0, 1, noise=0.3)
O = np.concatenate([O, O2]); A = np.concatenate([A, A2])
for r in range(ROUNDS):
    t1 = time.time()
    loss = fit(net, O, A, epochs=8 if r < ROUNDS - 1 else 20)
    t2 = time.time()
    beta = max(0.0, 0.5 * (1 - r / 3))
    On, An, s, s3 = rollout(net, beta, 100 + r)
    _, _, se, se3 = rollout(net, 0.0, 10_000 + r) if beta > 0 else (None, None, s, s3)
    O = np.concatenate([O, On]); A = np.concatenate([A, An])
    print(f"round {r}: loss {loss:.4f} fit {t2-t1:.0f}s  beta {beta:.2f} mixed {s:.2f}  learner {se:.2f} / 1e-3 {se3:.2f}  labels {len(O)}  {time.time()-t1:.0f}s", flush=True)
torch.save(net.state_dict(), "net.pt")

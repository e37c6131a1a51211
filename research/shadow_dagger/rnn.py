"""DAgger with mpc as a shadow expert, learner = GRU over (goal-relative obs, previous applied action)."""
import sys, time
import numpy as np, torch, gymnasium as gym
from underactuated_env.vector import Underactuated2RVectorEnv
from underactuated_env.wrappers import goal_relative
from underactuated_env.task import obs_to_state
from underactuated_env.dynamics import wrap_angle
from controllers.mpc import MPCController

torch.set_num_threads(2)
B = int(sys.argv[1]); ROUNDS = int(sys.argv[2]); TAG = sys.argv[3]
HID = 128
DT = 0.025; T = int(20.0 / DT)
single = gym.make("Underactuated2R-v0")
env = Underactuated2RVectorEnv(num_envs=B, max_episode_steps=T + 5, terminate_on_success=False)

class RNN(torch.nn.Module):
    def __init__(s, d=10, h=HID):
        super().__init__()
        s.inp = torch.nn.Sequential(torch.nn.Linear(d, h), torch.nn.SiLU())
        s.gru = torch.nn.GRU(h, h, batch_first=False)
        s.head = torch.nn.Sequential(torch.nn.Linear(2 * h, h), torch.nn.SiLU(), torch.nn.Linear(h, 1))
    def forward(s, x, h0=None):  # x (T, B, d)
        z = s.inp(x)
        y, h = s.gru(z, h0)
        return torch.tanh(s.head(torch.cat([y, z], -1))), h

def inputs(obs, prev):
    return np.concatenate([goal_relative(obs, 10.0), prev], -1).astype(np.float32)

def rollout(net, frac_expert, seed, noise=0.0):
    expert = MPCController.from_env(single, robust=False)
    obs, _ = env.reset(seed=seed)
    start = np.ones(B, bool)
    rng = np.random.default_rng(seed)
    use = np.arange(B) < round(frac_expert * B)
    X, A, errs = [], [], []
    prev = np.zeros((B, 1), np.float32); h = None
    for t in range(T):
        ae, _ = expert.predict(obs, episode_start=start); start[:] = False
        x = inputs(obs, prev)
        X.append(x); A.append(ae.copy())
        if net is not None:
            with torch.no_grad():
                al, h = net(torch.as_tensor(x)[None], h)
            al = al[0].numpy()
        else:
            al = ae
        a = np.where(use[:, None], np.clip(ae + noise * rng.standard_normal(ae.shape), -1, 1), al).astype(np.float32)
        prev = a
        obs, *_ = env.step(a)
        s, g = obs_to_state(obs)
        errs.append(np.abs(np.concatenate([wrap_angle(s[:, :2] - g), s[:, 2:]], 1)).max(1))
    errs = np.array(errs); hold = int(10 / DT)
    ok = (errs[-hold:] < 0.05).all(0); ok3 = (errs[-hold:] < 1e-3).all(0)
    lm = ~use if (~use).any() else use
    return np.stack(X), np.stack(A), ok[lm].mean(), ok3[lm].mean(), float(np.median(errs.min(0)[lm]))

def fit(net, X, A, epochs, lr, bs=32, chunk=100):
    """X (T, N, d), A (T, N, 1): full-episode sequences; truncated BPTT in chunks with carried state."""
    opt = torch.optim.Adam(net.parameters(), lr=lr)
    Xt, At = torch.as_tensor(X), torch.as_tensor(A)
    N = Xt.shape[1]; tot = 0.0; cnt = 0
    for ep in range(epochs):
        perm = torch.randperm(N)
        tot = 0.0; cnt = 0
        for k in range(0, N, bs):
            idx = perm[k:k + bs]
            h = None
            for c in range(0, T, chunk):
                y, h = net(Xt[c:c + chunk, idx], h)
                h = h.detach()
                loss = ((y - At[c:c + chunk, idx]) ** 2).mean()
                opt.zero_grad(); loss.backward(); torch.nn.utils.clip_grad_norm_(net.parameters(), 1.0); opt.step()
                tot += float(loss.detach()); cnt += 1
    return tot / cnt

torch.manual_seed(0)
t0 = time.time()
Xs, As = [], []
for s in range(8):
    X, A, ok, _, _ = rollout(None, 1.0, s, noise=0.0 if s < 4 else 0.2)
    Xs.append(X); As.append(A)
X = np.concatenate(Xs, 1); A = np.concatenate(As, 1)
print("expert data", X.shape, f"{time.time()-t0:.0f}s", flush=True)
net = RNN()
for k in range(6):
    t1 = time.time()
    loss = fit(net, X, A, epochs=5, lr=1e-3 if k < 4 else 3e-4)
    print(f"bc epochs {5*(k+1)}: loss {loss:.4f} {time.time()-t1:.0f}s", flush=True)
    torch.save(net.state_dict(), f"{TAG}-bc.pt")
for r in range(ROUNDS):
    t1 = time.time()
    frac = max(0.0, 0.5 - 0.1 * r)
    Xn, An, s, s3, close = rollout(net, frac, 1000 + r, noise=0.2)
    t2 = time.time()
    X = np.concatenate([X, Xn], 1); A = np.concatenate([A, An], 1)
    loss = fit(net, X, A, epochs=2, lr=3e-4)
    print(f"round {r}: learner {s:.2f} / 1e-3 {s3:.2f} closest {close:.3f} (expert share {frac:.1f}) roll {t2-t1:.0f}s loss {loss:.4f} fit {time.time()-t2:.0f}s episodes {X.shape[1]}", flush=True)
    torch.save(net.state_dict(), f"{TAG}.pt")

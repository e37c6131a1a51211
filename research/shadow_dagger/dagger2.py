import sys, time
B = int(sys.argv[1]); ROUNDS = int(sys.argv[2]); TAG = sys.argv[3]
sys.argv_rounds = ROUNDS; sys.argv = [sys.argv[0], str(B), "0"]
exec(open(__import__("pathlib").Path(__file__).with_name("proto.py")).read().split("torch.manual_seed(0)")[0])
ROUNDS = int(sys.argv_rounds)

def rollout2(net, frac_expert, seed, noise=0.0):
    """Per-episode: the first frac_expert of the envs are flown by the expert (+ noise), the rest by the learner."""
    expert = MPCController.from_env(single, robust=False)
    obs, _ = env.reset(seed=seed)
    start = np.ones(B, bool)
    rng = np.random.default_rng(seed)
    use = np.arange(B) < round(frac_expert * B)
    O, A, errs = [], [], []
    T0 = time.time()
    for t in range(T):
        ae, _ = expert.predict(obs, episode_start=start)
        start[:] = False
        O.append(obs.copy()); A.append(ae.copy())
        with torch.no_grad():
            al = net(torch.as_tensor(feats(obs))).numpy()
        a = np.where(use[:, None], np.clip(ae + noise * rng.standard_normal(ae.shape), -1, 1), al)
        obs, *_ = env.step(a.astype(np.float32))
        s, g = obs_to_state(obs)
        errs.append(np.abs(np.concatenate([wrap_angle(s[:, :2] - g), s[:, 2:]], 1)).max(1))
        if t % 200 == 0: print('  step', t, f'{time.time()-T0:.0f}s', flush=True)
    errs = np.array(errs); hold = int(10 / DT)
    ok = (errs[-hold:] < 0.05).all(0); ok3 = (errs[-hold:] < 1e-3).all(0)
    closest = errs.min(0)
    return np.concatenate(O), np.concatenate(A), ok[~use].mean(), ok3[~use].mean(), np.median(closest[~use])

torch.manual_seed(0)
t0 = time.time()
data = [rollout(None, 1.0, s) for s in range(4)]
O = np.concatenate([d[0] for d in data]); A = np.concatenate([d[1] for d in data])
net = Net(); net.load_state_dict(torch.load(str(__import__("pathlib").Path(__file__).with_name("bc.pt"))))
print("start", len(O), f"{time.time()-t0:.0f}s", flush=True)
for r in range(ROUNDS):
    t1 = time.time()
    frac = max(0.0, 0.5 - 0.1 * r)
    On, An, s, s3, close = rollout2(net, frac, 1000 + r, noise=0.2)
    t2 = time.time()
    O = np.concatenate([O, On]); A = np.concatenate([A, An])
    loss = fit(net, O, A, epochs=6, lr=5e-4)
    print(f"round {r}: learner {s:.2f} / 1e-3 {s3:.2f} closest {close:.3f} (expert share {frac:.1f}) roll {t2-t1:.0f}s  loss {loss:.4f} fit {time.time()-t2:.0f}s labels {len(O)}", flush=True)
    torch.save(net.state_dict(), f"{TAG}.pt")

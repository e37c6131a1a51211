import sys, time
sys.argv = [sys.argv[0], "64", "0"]
exec(open(__import__("pathlib").Path(__file__).with_name("proto.py")).read().split("torch.manual_seed(0)")[0])
torch.manual_seed(0)
t0 = time.time()
data = [rollout(None, 1.0, s) for s in range(4)]
O = np.concatenate([d[0] for d in data]); A = np.concatenate([d[1] for d in data])
print("labels", len(O), "expert", [d[2] for d in data], f"{time.time()-t0:.0f}s", flush=True)
# how much is hold?
s, g = obs_to_state(O)
e = np.abs(np.concatenate([wrap_angle(s[:, :2] - g), s[:, 2:]], 1)).max(1)
print("share within 0.05:", (e < 0.05).mean(), " |a|>0.9:", (np.abs(A) > 0.9).mean())
net = Net()
for k in range(6):
    t1 = time.time()
    loss = fit(net, O, A, epochs=10, lr=1e-3 if k < 4 else 3e-4)
    print(f"epochs {10*(k+1)}: loss {loss:.4f} {time.time()-t1:.0f}s", flush=True)
_, _, s5, s3 = rollout(net, 0.0, 777)
print("closed loop", s5, s3)
torch.save(net.state_dict(), str(__import__("pathlib").Path(__file__).with_name("bc.pt")))

"""The cycle clone: a structured learned policy, a network inside hand-written segments.

The base is aligned by a fixed exact primitive; where it is aligned the network names the next segment (a
coast, a Fig. 2 cycle or a push of the base) and its length, amplitude and sign; the segment is built
exactly from them. Trained by DAgger from a cycle-based expert. Modules: :mod:`.network` (inputs, MLP,
loading), :mod:`.segments` (segment policies, DAgger), :mod:`.brake` (the alignment and the braking push),
:mod:`.expert` (the experts and segment kinds), :mod:`.policy` (the clone as a policy), :mod:`.train`
(``python -m training.cycle_clone``).
"""

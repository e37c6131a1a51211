"""``python -m training.cycle_clone``: train a cycle clone (:func:`training.cycle_clone.train.main`)."""

from training.cycle_clone.train import main

raise SystemExit(main())

{seed: 7, dynamics: {damping: 0.1, safety_factor: 0.5}, elastic: {strain: 1e-4}}

name: minimal
seed: 3

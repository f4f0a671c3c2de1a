# In the fuzzer's folder the input itself is input.yaml: exercises the base: cycle check.
base: input.yaml
seed: 5

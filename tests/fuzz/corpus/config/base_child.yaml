# Inherits from a file that does not exist in the fuzzer's folder: exercises the base: error path.
base: parent.yaml
bonds:
  modulus: 1e11

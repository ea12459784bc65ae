"""The controller's Python side, beside its C core in firmware_c/.

- `design`, `design_lq`: the offline design step (report block 4): per database case the
  identified-form theta0, the estimator gain L0, the gains K1/K2 and block 5's signature,
  written to firmware_c/generated/design/ (``python -m rac.design``);
- `reference`, `stfa_reference`: the Python reference of the C core's blocks 5-9;
- `binding`: the C core through ctypes (firmware_c/bindings/rac_py.c).

It imports the plant package (the model database the design is made on) and the wire
package, never the rig (`hil`).
"""

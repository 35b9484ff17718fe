# Shared base of the application tests: a short compress/hold/release
# protocol on coarse meshes, with the fields (at 0, 6, 8 and 12 s).
set Output directory = output
subsection Loading
  set Plate speed      = 3e-6
  set Compression time = 6
  set Hold time        = 2
  set Release          = slow
  set End time         = 12
end
subsection Output
  set Write fields = true
end

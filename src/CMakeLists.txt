# Stages, leaves first: number and diag depend on nothing of ours; algebra on number; lang on diag,
# number and algebra; print on lang's values; repl and cli on everything.
add_subdirectory(number)
add_subdirectory(algebra)
foreach(part diag lang print repl cli)
  add_subdirectory(${part})
endforeach()

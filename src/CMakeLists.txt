# Stages, leaves first: number and diag depend on nothing of ours; algebra on number; lang on diag,
# number and algebra; draw (the pictures' geometry and SVG, in doubles) on nothing; print on lang's
# values and draw; repl and cli on everything.
add_subdirectory(number)
add_subdirectory(algebra)
add_subdirectory(draw)
foreach(part diag lang print repl cli)
  add_subdirectory(${part})
endforeach()

# Writes OUT, a copy of IN (the shipped annotations/tuning.xml) with FROM replaced by TO, so the CLI
# tests' tuning variants follow the shipped file. Fails when FROM is not in IN.
file(READ "${IN}" text)
string(FIND "${text}" "${FROM}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${IN} has no ${FROM}")
endif()
string(REPLACE "${FROM}" "${TO}" text "${text}")
file(WRITE "${OUT}" "${text}")

# The claims table's rules on inputs of known answer (the fast tier).
tapsim_add_test(claims_rules test_claims.cpp LIBS tapsim_claims LABELS unit)

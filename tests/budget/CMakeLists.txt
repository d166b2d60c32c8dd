# The budget's store on hand-made plans and files (the fast tier).
tapsim_add_test(budget_store test_store.cpp LIBS tapsim_budget LABELS unit)

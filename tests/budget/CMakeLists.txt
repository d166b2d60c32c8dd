# The budget's store on hand-made plans and files (the fast tier).
tapsim_add_test(budget_store test_store.cpp LIBS tapsim_budget LABELS unit)
# Its tables: a row's rounding, a choice's label, what holds of a number.
tapsim_add_test(budget_tables test_tables.cpp LIBS tapsim_budget LABELS unit)

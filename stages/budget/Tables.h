// The budget's tables (figures/budget.mk): the table of every shift, from the
// stored results, and what holds of each number under the choices, from
// that table.
#pragma once

#include <string>
#include <vector>

namespace tapsim::budget {

// What a choice is, for the tables: the "label" of CHOICES_DIR/<choice>.json
// (a choice of the window or of the simulation: a scene variant, plan), else
// that of a choice of the fit or of the analysis the budget makes by its
// options (from<N>, plateau, uniform, rho0-free, rhoinf-steady, covariance,
// own, dc<cut-off>). InputError naming the file and key, or the choice.
std::string choiceLabel(const std::string& choice, const std::string& choicesDir);

// One row of the table: `quantity` of the stored result `shiftFile`, the
// shift of `number` by `choice` (of `kind`: analysis, simulation or fit),
// judged by its own reading `ownFile` (the base against itself).
struct TableRow {
    std::string number, choice, kind, quantity, shiftFile, ownFile;
};

// The row of NUMBER|CHOICE|KIND|QUANTITY|SHIFT.tsv|OWN.tsv (option `what`).
TableRow parseTableRow(const std::string& text, const std::string& what);

// The table: a header naming each column, then per row the number, the
// choice's label, the kind, the base, variant, shift, shift_error and
// replicas of the shift file's row `quantity` with the own reading's error
// as own_error and its base as value (all runs, by the current code), and
// the code that made the shift. Values to 5 significant digits, shifts to 3,
// errors to 2; NaN as it is. InputError naming a file without that quantity.
std::string shiftTable(const std::vector<TableRow>& rows, const std::string& choicesDir);

// What holds, from the shift table's text (`file` for messages): per number
// (in the table's order) its value and own error, the range of its value
// under the choices (each finite shift added to the value; alpha's range ends
// at 1, the law's bound, Eq. 6), the choices that move it by more than its
// own error and more than twice the shift's error, those whose shift exceeds
// its own error but not twice the shift's error or whose fit did not converge
// (not resolved), and whether it holds under every choice ("yes", "no", "not
// resolved"). A choice whose shift other code than the current made is
// marked "[older code]".
std::string holdsTable(const std::string& shiftTableText, const std::string& file);

}  // namespace tapsim::budget

#include "ItemList.h"

#include <algorithm>

#include "Errors.h"

namespace tapsim {

std::vector<std::string> splitList(const std::string& text, const std::string& what) {
    std::vector<std::string> items;
    std::size_t from = 0;
    while (true) {
        const auto comma = text.find(',', from);
        const std::string item = text.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
        if (item.empty()) throw InputError(what + ": \"" + text + "\" holds an empty item");
        if (std::find(items.begin(), items.end(), item) != items.end())
            throw InputError(what + ": \"" + item + "\" is given twice");
        items.push_back(item);
        if (comma == std::string::npos) return items;
        from = comma + 1;
    }
}

}  // namespace tapsim

#include "paint/compound_command.h"

namespace overcoat {
namespace {

class CompoundCommand final : public DocumentCommand {
 public:
  CompoundCommand(std::string name, std::vector<std::unique_ptr<DocumentCommand>> parts)
      : name_(std::move(name)), parts_(std::move(parts)) {}
  std::string name() const override { return name_; }
  void apply(DocumentState& state) override {
    std::size_t done = 0;
    try {
      for (; done < parts_.size(); ++done) parts_[done]->apply(state);
    } catch (...) {
      while (done > 0) parts_[--done]->revert(state);
      throw;
    }
  }
  void revert(DocumentState& state) override {
    for (std::size_t i = parts_.size(); i > 0; --i) parts_[i - 1]->revert(state);
  }

 private:
  std::string name_;
  std::vector<std::unique_ptr<DocumentCommand>> parts_;
};

}  // namespace

std::unique_ptr<DocumentCommand> compoundCommand(std::string name, std::vector<std::unique_ptr<DocumentCommand>> parts) {
  return std::make_unique<CompoundCommand>(std::move(name), std::move(parts));
}

}  // namespace overcoat

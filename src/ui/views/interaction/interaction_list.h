#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "ui/views/interaction/view_interaction.h"

namespace voxscope::ui {

/// A view's interaction objects in the order they are offered events, and the one that owns
/// the gesture in progress (from the press it took to the release of that button).
class InteractionList {
public:
    /// Appends; returns the object, which the list owns.
    template <class Interaction>
    Interaction* add(std::unique_ptr<Interaction> interaction) {
        Interaction* added = interaction.get();
        m_interactions.push_back(std::move(interaction));
        return added;
    }

    bool press(const ViewContext& context, const QMouseEvent& event);
    /// A move drags the gesture in progress; without one (hovering) it is no object's.
    bool move(const ViewContext& context, const QMouseEvent& event);
    bool release(const ViewContext& context, const QMouseEvent& event);
    bool wheel(const ViewContext& context, const QWheelEvent& event);
    bool takesKey(const ViewContext& context, const QKeyEvent& event) const;
    bool key(const ViewContext& context, const QKeyEvent& event);
    /// Ends the gesture in progress without its release.
    void cancel();
    bool inGesture() const { return m_owner != nullptr; }

private:
    std::vector<std::unique_ptr<ViewInteraction>> m_interactions;
    ViewInteraction* m_owner = nullptr;
    Qt::MouseButton m_ownerButton = Qt::NoButton;
};

}  // namespace voxscope::ui

#include "ui/views/interaction/interaction_list.h"

#include <QMouseEvent>

namespace voxscope::ui {

bool InteractionList::press(const ViewContext& context, const QMouseEvent& event) {
    if (m_owner) {
        return true;  // one gesture at a time: another button meanwhile does nothing
    }
    for (const auto& interaction : m_interactions) {
        if (interaction->press(context, event)) {
            m_owner = interaction.get();
            m_ownerButton = event.button();
            return true;
        }
    }
    return false;
}

bool InteractionList::move(const ViewContext& context, const QMouseEvent& event) {
    if (!m_owner) {
        return false;
    }
    m_owner->drag(context, event);
    return true;
}

bool InteractionList::release(const ViewContext& context, const QMouseEvent& event) {
    if (!m_owner || event.button() != m_ownerButton) {
        return false;
    }
    ViewInteraction* owner = std::exchange(m_owner, nullptr);
    m_ownerButton = Qt::NoButton;
    return owner->release(context, event);
}

bool InteractionList::wheel(const ViewContext& context, const QWheelEvent& event) {
    for (const auto& interaction : m_interactions) {
        if (interaction->wheel(context, event)) {
            return true;
        }
    }
    return false;
}

bool InteractionList::takesKey(const ViewContext& context, const QKeyEvent& event) const {
    for (const auto& interaction : m_interactions) {
        if (interaction->takesKey(context, event)) {
            return true;
        }
    }
    return false;
}

bool InteractionList::key(const ViewContext& context, const QKeyEvent& event) {
    for (const auto& interaction : m_interactions) {
        if (interaction->key(context, event)) {
            return true;
        }
    }
    return false;
}

void InteractionList::cancel() {
    for (const auto& interaction : m_interactions) {
        interaction->cancel();
    }
    m_owner = nullptr;
    m_ownerButton = Qt::NoButton;
}

}  // namespace voxscope::ui

#pragma once

#include <QUndoCommand>
#include <concepts>
#include <utility>

#include "ui/document/merge_key.h"

namespace voxscope::ui {

/// An undo step as a snapshot pair of the part of an owner's state that an edit changes, put
/// back whole by the owner's restorePart(const Part&). Scenes hold a few dozen small nodes, a
/// transfer function is 4 kB and a volume layer shares its voxels, so copying the whole part is
/// cheap, and undo is then exact whatever the edit was (a deleted subtree comes back whole,
/// with its ids; a replaced volume with its data). Successive steps with equal merge keys (one
/// drag, one stroke) on the same part merge into one.
template <class Owner, class Part>
class SnapshotCommand : public QUndoCommand {
public:
    /// `kind`: one id per kind of part, not -1, for the parts whose steps may merge.
    SnapshotCommand(Owner& owner, const QString& text, Part before, Part after, MergeKey mergeKey,
                    int kind)
        : QUndoCommand(text),
          m_owner(owner),
          m_before(std::move(before)),
          m_after(std::move(after)),
          m_mergeKey(mergeKey),
          m_kind(kind) {}

    void undo() override { m_owner.restorePart(m_before); }
    void redo() override { m_owner.restorePart(m_after); }
    // QUndoStack asks two steps to merge only where their ids are equal and not -1; mergeWith
    // then compares the keys whole.
    int id() const override { return m_mergeKey.isNone() ? -1 : m_kind; }
    bool mergeWith(const QUndoCommand* other) override {
        const auto* same = dynamic_cast<const SnapshotCommand*>(other);
        if (!same || !m_mergeKey.mergesWith(same->m_mergeKey) || !sameTarget(*same)) {
            return false;
        }
        m_after = same->m_after;
        // A drag that ends where it began changes nothing: QUndoStack drops an obsolete step,
        // so the Edit menu's Undo names the edit below it, which is what Ctrl+Z then undoes
        // (a step that changes nothing would take a press and show nothing).
        if constexpr (std::equality_comparable<Part>) {
            setObsolete(m_after == m_before);
        }
        return true;
    }

private:
    // A part of one of several (a volume layer's) names what it belongs to.
    bool sameTarget(const SnapshotCommand& other) const {
        if constexpr (requires { m_after.node; }) {
            return m_after.node == other.m_after.node;
        } else {
            return true;
        }
    }

    Owner& m_owner;
    Part m_before, m_after;
    MergeKey m_mergeKey;
    int m_kind;
};

}  // namespace voxscope::ui

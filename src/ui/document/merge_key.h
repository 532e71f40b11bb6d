#pragma once

#include <cstdint>

#include "core/scene/scene.h"

namespace voxscope::ui {

/// Which successive undoable edits are one undo step: SceneDocument merges an edit into the
/// previous one when both carry equal keys that are not none (one drag, one stroke, the steps
/// of one spin box).
///
/// A value compared whole rather than an int from a numbering convention: the source is part
/// of the key, so keys made by two sources are never equal whatever their numbers (the old
/// ints had a property edit of node 991, 10 + 0 * 1000000 + 991, equal to the first drag's
/// 1001). A value rather than one allocator handing out keys, because the properties panel's
/// keys must come out equal on every call for one field of one node, without the panel keeping
/// a table of them; only what must never merge with its predecessor (a new drag, a new stroke)
/// takes a fresh serial.
class MergeKey {
public:
    /// None: never merges (a click, a check box, a dialog).
    MergeKey() = default;

    /// One mouse drag of a node in a view; call it at the press, each drag gets a new key.
    static MergeKey nodeDrag(core::NodeId node) {
        return {Source::NodeDrag, node, 0, nextSerial()};
    }
    /// One field of one node in the properties panel, numbered by the panel: its successive
    /// edits are one step, an edit of another field or node starts a new one.
    static MergeKey propertyField(core::NodeId node, int field) {
        return {Source::PropertyField, node, field, 0};
    }
    /// One spin box of the render settings, numbered by the panel.
    static MergeKey renderSetting(int field) {
        return {Source::RenderSetting, core::kNoNode, field, 0};
    }
    /// One drag of a render setting's handle (the iso value's line); call it at the press.
    static MergeKey renderSettingDrag() {
        return {Source::RenderSetting, core::kNoNode, -1, nextSerial()};
    }
    /// One window/level drag in a slice view; call it at the press.
    static MergeKey sliceWindowDrag() {
        return {Source::SliceWindow, core::kNoNode, 0, nextSerial()};
    }
    /// One stroke in the transfer-function editor; call it at the press.
    static MergeKey transferStroke() {
        return {Source::TransferStroke, core::kNoNode, 0, nextSerial()};
    }

    /// One drag (or one wheel burst) of a transfer-function peak's handle in the editor; call it
    /// at the press.
    static MergeKey transferPeakDrag() {
        return {Source::TransferPeak, core::kNoNode, 0, nextSerial()};
    }

    bool isNone() const { return m_source == Source::None; }
    /// Whether an edit with this key merges with the previous edit's `other`.
    bool mergesWith(const MergeKey& other) const { return !isNone() && *this == other; }
    friend bool operator==(const MergeKey&, const MergeKey&) = default;

private:
    enum class Source : std::uint8_t {
        None,
        NodeDrag,
        PropertyField,
        RenderSetting,
        TransferStroke,
        TransferPeak,
        SliceWindow
    };

    MergeKey(Source source, core::NodeId node, int field, std::uint64_t serial)
        : m_source(source), m_node(node), m_field(field), m_serial(serial) {}
    // GUI thread only, like the undo stack; 64 bits never wrap round to an old drag's serial.
    static std::uint64_t nextSerial() {
        static std::uint64_t serial = 0;
        return ++serial;
    }

    Source m_source = Source::None;
    core::NodeId m_node = core::kNoNode;
    int m_field = 0;
    std::uint64_t m_serial = 0;
};

}  // namespace voxscope::ui

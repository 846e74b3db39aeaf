// ObserverList: a VergenceObserver that forwards every event (fixation, rejection, frame, pursuit)
// to several observers in the order they were added, e.g. a log, a recorder and a progress printer.
#pragma once

#include <vector>

#include "controllers/vergence_controller.h"

namespace smart {

class ObserverList : public VergenceObserver {
 public:
  // Not owned; null is ignored.
  void add(VergenceObserver* o) {
    if (o) observers_.push_back(o);
  }
  void onFixation(const FixationEvent& f) override {
    for (auto* o : observers_) o->onFixation(f);
  }
  void onRejection(const RejectionEvent& r) override {
    for (auto* o : observers_) o->onRejection(r);
  }
  void onFrame(const FrameView& v) override {
    for (auto* o : observers_) o->onFrame(v);
  }
  void onLinkOutage(const LinkOutage& l) override {
    for (auto* o : observers_) o->onLinkOutage(l);
  }
  void onPursuit(const PursuitEvent& p) override {
    for (auto* o : observers_) o->onPursuit(p);
  }

 private:
  std::vector<VergenceObserver*> observers_;
};

}  // namespace smart

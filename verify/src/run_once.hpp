#pragma once
// Results computed once per process and shared: the checks run side by side
// (run_checks), and some need the very same CFD run (cfd-bounce-stokes's St 58
// and St 301 sets are cfd-bounce-roughness's). The first caller of a key runs
// it; a caller that comes while it runs waits for it. A failure is shared too.
#include <functional>
#include <future>
#include <map>
#include <mutex>
#include <string>

namespace bouncekit::verify {

template <class T>
class RunOnce {
 public:
  // make()'s result for this key; *ran says whether this call ran it.
  T get(const std::string& key, const std::function<T()>& make, bool* ran = nullptr) {
    std::promise<T> promise;
    std::shared_future<T> result;
    bool mine = false;
    {
      std::lock_guard lock(mutex_);
      auto it = done_.find(key);
      mine = it == done_.end();
      result = mine ? done_.emplace(key, promise.get_future().share()).first->second : it->second;
    }
    if (mine) {
      try {
        promise.set_value(make());
      } catch (...) {
        promise.set_exception(std::current_exception());
      }
    }
    if (ran) *ran = mine;
    return result.get();
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_future<T>> done_;
};

}  // namespace bouncekit::verify

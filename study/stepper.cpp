#include "study/stepper.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace catapult {

using namespace SimTK;

void runWithDenseOutput(const System& system, Integrator& integ, double t_end, double dt,
                        const StepperHooks& hooks) {
    integ.setFinalTime(t_end);
    integ.setReturnEveryInternalStep(true);
    const int n = static_cast<int>(std::floor(t_end / dt + 1e-9));
    HandleEventsOptions opts(integ.getConstraintToleranceInUse());

    // The start of the current step: time, y and ẏ.
    const State& adv = integ.getAdvancedState();
    system.realize(adv, Stage::Acceleration);
    State rep = adv;
    if (hooks.restart) hooks.restart(adv);
    double t0 = adv.getTime();
    Vector y0 = adv.getY(), f0 = adv.getYDot();
    int k = 1;

    auto emit = [&]() {
        system.realize(adv, Stage::Acceleration);
        const double t1 = adv.getTime();
        if (t1 <= t0) return;
        const Vector& y1 = adv.getY();
        const Vector& f1 = adv.getYDot();
        if (hooks.sync) hooks.sync(adv, rep);
        const double h = t1 - t0;
        for (; k <= n && k * dt <= t1 + 1e-12 * t_end; ++k) {
            const double t = std::min(k * dt, t1);
            const double s = (t - t0) / h, s2 = s * s, s3 = s2 * s;
            const double h00 = 2 * s3 - 3 * s2 + 1, h10 = (s3 - 2 * s2 + s) * h;
            const double h01 = -2 * s3 + 3 * s2, h11 = (s3 - s2) * h;
            rep.setTime(t);
            Vector& y = rep.updY();
            for (int i = 0; i < y.size(); ++i)
                y[i] = h00 * y0[i] + h10 * f0[i] + h01 * y1[i] + h11 * f1[i];
            if (hooks.report) hooks.report(rep);
        }
        if (hooks.step) hooks.step(adv);
        t0 = t1;
        y0 = y1;
        f0 = f1;
    };

    const double H = hooks.macro_step;
    const bool coupled = hooks.exchange || H > 0;
    double boundary = Infinity;
    // At a boundary (and at the start): the exchange, which sets the next one.
    auto exchange = [&]() {
        double h = H;
        if (hooks.exchange) {
            h = hooks.exchange(integ.updAdvancedState());
            integ.reinitialize(Stage::Dynamics, false);
            system.realize(adv, Stage::Acceleration);
            if (hooks.sync) hooks.sync(adv, rep);
            f0 = adv.getYDot();
        }
        if (!(h > 0)) throw std::runtime_error(fmt::format("macro step {} s at t = {} s is not > 0", h, adv.getTime()));
        boundary = std::min(adv.getTime() + h, t_end);
    };
    if (hooks.exchange) {
        exchange();
        rep = adv;
        if (hooks.restart) hooks.restart(adv);
    } else if (H > 0) {
        boundary = std::min((std::floor(t0 / H + 1e-9) + 1) * H, t_end);
    }
    while (k <= n) {
        const Integrator::SuccessfulStepStatus status = integ.stepTo(t_end, boundary);
        emit();
        if (status == Integrator::ReachedEventTrigger) {
            HandleEventsResults res;
            system.handleEvents(integ.updAdvancedState(), Event::Cause::Triggered,
                                integ.getTriggeredEvents(), opts, res);
            integ.reinitialize(res.getLowestModifiedStage(),
                               res.getExitStatus() == HandleEventsResults::ShouldTerminate);
            // The handlers changed the state at t0: restart the step data.
            system.realize(adv, Stage::Acceleration);
            rep = adv;
            if (hooks.restart) hooks.restart(adv);
            y0 = adv.getY();
            f0 = adv.getYDot();
            if (hooks.step) hooks.step(adv);
        }
        if (coupled && adv.getTime() >= boundary - 1e-12 * t_end) {
            if (adv.getTime() < t_end) exchange();
            continue;
        }
        if (status == Integrator::EndOfSimulation) {
            if (k <= n)
                throw std::runtime_error(fmt::format("the integrator ended the run at t = {:.4f} s", adv.getTime()));
        }
    }
}

}  // namespace catapult

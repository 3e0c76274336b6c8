package org.smas.fcl.engine;

import org.smas.fcl.Accumulation;

/** COGS: the mean of the singleton positions weighted by their accumulated degrees. */
final class Singletons {
    private Singletons() {
    }

    static double centroid(OutputModel model, ActivatedSet set, Accumulation accumulation) {
        double sum = 0;
        double weighted = 0;
        for (int t = 0; t < model.termCount; t++) {
            double x = model.singletons[t];
            if (model.variable.rangeGiven() && (x < model.lo || x > model.hi)) {
                continue;
            }
            double w = 0;
            boolean hit = false;
            for (int e = 0; e < set.count; e++) {
                if (set.term[e] == t) {
                    double d = set.level[e]; // MIN or PROD of a degree with a singleton's peak 1
                    w = hit ? accumulation.combine(w, d) : d;
                    hit = true;
                }
            }
            if (hit) {
                sum += w;
                weighted += x * w;
            }
        }
        return sum > 0 ? weighted / sum : Double.NaN;
    }
}

/**
 * The reports a match leaves: {@link org.smas.report.SimReport} (the simulator's ground truth) and
 * {@link org.smas.report.CoachReport} (the coach's counts), typed records that the processes write as JSON
 * ({@link org.smas.report.ReportJson}) and the in-process engine hands over as they are. The launcher merges
 * them into the match summary.
 */
package org.smas.report;
